#include "cograsp/dds/waitset.h"

#include <stdexcept>

namespace cograsp {
namespace dds {

namespace fdds = eprosima::fastdds::dds;

WaitSet::WaitSet(const Participant& participant) : core_(participant.core()) {
  Attach(core_->interrupt_condition());
}

WaitSet::~WaitSet() {
  // A condition deleted meanwhile (its reader is gone) has already left the set.
  fdds::ConditionSeq attached;
  wait_set_.get_conditions(attached);
  for (const fdds::Condition* condition : attached) wait_set_.detach_condition(*condition);
}

void WaitSet::Attach(const fdds::Condition& condition) {
  if (wait_set_.attach_condition(condition) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("dds: cannot attach a condition to a WaitSet");
  }
}

bool WaitSet::Wait(std::chrono::milliseconds timeout) const {
  return internal::WaitOn(wait_set_, timeout);
}

}  // namespace dds
}  // namespace cograsp
