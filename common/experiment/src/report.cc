#include "cograsp/experiment/report.h"
namespace cograsp {
ReportSummary WriteReport(const ExperimentSpec&, const std::string&, const ReportOptions&) { return {}; }
}
