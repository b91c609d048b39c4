#include "cograsp/model/mesh.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/spdlog.h>

namespace cograsp {
namespace {

using Eigen::Vector3d;

void AppendNodeMeshes(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                      std::vector<Vector3d>* points, std::vector<Eigen::Vector3i>* faces) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(points->size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      points->emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      faces->emplace_back(base + static_cast<int>(face.mIndices[0]),
                          base + static_cast<int>(face.mIndices[1]),
                          base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    AppendNodeMeshes(scene, node->mChildren[c], transform, points, faces);
  }
}

// ---------------------------------------------------------------------------
// Screens that PLY and OFF files pass before assimp reads them. Debian's assimp
// 5.2.5 loops forever on a PLY header without end_header, reads past the data
// of a binary PLY that is shorter than its header declares, and aborts in
// post-processing on faces its readers declared but did not fill (an OFF body
// with fewer lines than its counts). Each screen is a parser of the format, in
// the subset that assimp reads as the format means it, and names the first
// thing that is wrong; common/model/README.md lists the rules and why.

/// What a screen found wrong; LoadTriangleMesh prefixes the file.
struct Refusal {
  std::string why;
};

[[noreturn]] void Refuse(std::string why) { throw Refusal{std::move(why)}; }

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

/// The blank-separated tokens of @p line into @p tokens (reused: no allocation per line).
void SplitBlanks(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsBlank(line[i])) ++i;
    if (i > start) tokens->push_back(line.substr(start, i - start));
  }
}

/// A token for a message: at most 24 characters, bytes outside printable ASCII as '?'.
std::string Quoted(std::string_view token) {
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < 24; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return out + (token.size() > 24 ? "...'" : "'");
}

/// A decimal number such as "-1.5e-3", "2" or ".5" that is finite as a double.
bool ParseFinite(std::string_view s, double* value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(*value);
}

/// A decimal integer ("-12", "7"; no '+', no exponent).
bool ParseInteger(std::string_view s, long long* value) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  return ec == std::errc() && end == s.data() + s.size();
}

// --- PLY -------------------------------------------------------------------

/// Header lines up to end_header must fit here (assimp reads the header line by
/// line until end_header, without an end).
constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;
constexpr long long kMaxPlyCount = std::numeric_limits<int>::max();

enum class PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

struct PlyTypeName {
  std::string_view name;
  PlyType type;
};

// The type names of the PLY format and their sized aliases, as assimp reads them.
constexpr PlyTypeName kPlyTypes[] = {
    {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUInt8},
    {"uint8", PlyType::kUInt8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
    {"ushort", PlyType::kUInt16},  {"uint16", PlyType::kUInt16},   {"int", PlyType::kInt32},
    {"int32", PlyType::kInt32},    {"uint", PlyType::kUInt32},     {"uint32", PlyType::kUInt32},
    {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
    {"float64", PlyType::kFloat64}};

std::string_view PlyTypeNameOf(PlyType type) {
  for (const PlyTypeName& t : kPlyTypes) {
    if (t.type == type) return t.name;
  }
  return "?";
}

std::size_t PlySize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

bool PlyIsReal(PlyType type) { return type == PlyType::kFloat32 || type == PlyType::kFloat64; }

/// The range of an integer type.
std::pair<long long, long long> PlyRange(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
      return {-128, 127};
    case PlyType::kUInt8:
      return {0, 255};
    case PlyType::kInt16:
      return {-32768, 32767};
    case PlyType::kUInt16:
      return {0, 65535};
    case PlyType::kInt32:
      return {-2147483648LL, 2147483647LL};
    default:
      return {0, 4294967295LL};
  }
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count_type = PlyType::kUInt8;  ///< the length's type, for a list
  PlyType type = PlyType::kFloat32;      ///< the value's type, or a list item's
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian } format = Format::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;       ///< offset of the first byte after end_header's line
  bool ends_in_crlf = false;  ///< end_header's line ends in "\r\n"
  int lines = 0;              ///< header lines, end_header included
};

bool IsVertexIndexList(const std::string& name) {
  return name == "vertex_indices" || name == "vertex_index";
}

PlyHeader ParsePlyHeader(std::string_view data) {
  PlyHeader header;
  std::size_t pos = 0;
  enum class Last { kOther, kElement, kProperty } last = Last::kOther;
  for (;;) {
    const std::size_t newline = data.substr(0, kMaxPlyHeaderBytes).find('\n', pos);
    if (newline == std::string_view::npos) {
      Refuse("PLY header: no end_header line within the first " +
             std::to_string(kMaxPlyHeaderBytes) + " bytes");
    }
    std::string_view line = data.substr(pos, newline - pos);
    pos = newline + 1;
    const int n = ++header.lines;
    const std::string where = "PLY line " + std::to_string(n) + ": ";
    header.ends_in_crlf = !line.empty() && line.back() == '\r';
    if (header.ends_in_crlf) line.remove_suffix(1);
    for (const char c : line) {
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
        Refuse(where + "control character in the header");
      }
    }
    std::vector<std::string_view> t;
    SplitBlanks(line, &t);
    if (n == 1) {
      if (line != "ply") Refuse(where + "the first line must be 'ply', not " + Quoted(line));
      continue;
    }
    if (n == 2) {
      if (t.size() != 3 || t[0] != "format" || t[2] != "1.0" ||
          (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian")) {
        Refuse(where + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      }
      header.format = t[1] == "ascii"                  ? PlyHeader::Format::kAscii
                      : t[1] == "binary_little_endian" ? PlyHeader::Format::kBinaryLittleEndian
                                                       : PlyHeader::Format::kBinaryBigEndian;
      continue;
    }
    if (t.empty()) Refuse(where + "blank line in the header");
    if (IsBlank(line.front())) Refuse(where + "header line starts with a blank");
    if (t[0] == "comment" || t[0] == "obj_info") {
      last = Last::kOther;
    } else if (t[0] == "element") {
      if (t.size() != 3) Refuse(where + "expected 'element NAME COUNT'");
      if (t[1] != "vertex" && t[1] != "face" && t[1] != "edge") {
        Refuse(where + "element " + Quoted(t[1]) + " is not read (vertex, face and edge are)");
      }
      for (const PlyElement& e : header.elements) {
        if (e.name == t[1]) Refuse(where + "second element " + Quoted(t[1]));
      }
      PlyElement element;
      element.name = std::string(t[1]);
      if (!ParseInteger(t[2], &element.count) || element.count < 0 ||
          element.count > kMaxPlyCount) {
        Refuse(where + "element count " + Quoted(t[2]) + " is not an integer in 0.." +
               std::to_string(kMaxPlyCount));
      }
      header.elements.push_back(std::move(element));
      last = Last::kElement;
    } else if (t[0] == "property") {
      // assimp ends an element's property list at the first other line.
      if (last == Last::kOther) {
        Refuse(where + "a property line must follow its element line or another property line");
      }
      PlyProperty property;
      property.list = t.size() > 1 && t[1] == "list";
      if (t.size() != (property.list ? 5u : 3u)) {
        Refuse(where + "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      auto type_of = [&](std::string_view name) {
        for (const PlyTypeName& type : kPlyTypes) {
          if (type.name == name) return type.type;
        }
        Refuse(where + "unknown property type " + Quoted(name));
      };
      if (property.list) {
        property.count_type = type_of(t[2]);
        if (PlyIsReal(property.count_type)) {
          Refuse(where + "a list's length type must be an integer type, not " + Quoted(t[2]));
        }
      }
      property.type = type_of(t[t.size() - 2]);
      property.name = std::string(t.back());
      PlyElement& element = header.elements.back();
      for (const PlyProperty& p : element.properties) {
        if (p.name == property.name) Refuse(where + "second property " + Quoted(t.back()));
      }
      if (element.name == "face" && IsVertexIndexList(property.name) &&
          (!property.list || PlyIsReal(property.type))) {
        Refuse(where + "a face's " + property.name + " must be a list of integers");
      }
      element.properties.push_back(std::move(property));
      last = Last::kProperty;
    } else if (t[0] == "end_header" && t.size() == 1) {
      break;
    } else {
      Refuse(where + "unknown header line " + Quoted(t[0]));
    }
  }
  header.body = pos;
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const PlyElement& e : header.elements) {
    if (e.properties.empty()) Refuse("PLY header: element " + e.name + " has no properties");
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") {
      if (vertex == nullptr) Refuse("PLY header: element face comes before element vertex");
      face = &e;
    }
  }
  if (vertex == nullptr || face == nullptr) {
    Refuse("PLY header: a mesh needs a vertex and a face element");
  }
  for (const char* axis : {"x", "y", "z"}) {
    const auto p = std::find_if(vertex->properties.begin(), vertex->properties.end(),
                                [&](const PlyProperty& q) { return q.name == axis; });
    if (p == vertex->properties.end() || p->list) {
      Refuse(std::string("PLY header: element vertex has no property ") + axis);
    }
  }
  if (std::none_of(face->properties.begin(), face->properties.end(),
                   [](const PlyProperty& p) { return IsVertexIndexList(p.name); })) {
    Refuse("PLY header: element face has no list vertex_indices");
  }
  return header;
}

/// The data of an ascii PLY: one element per line, values separated by blanks.
class PlyAsciiReader {
 public:
  PlyAsciiReader(std::string_view body, int header_lines) : body_(body), line_(header_lines) {}

  void BeginElement(const PlyElement& element, long long index) {
    element_ = &element;
    index_ = index;
    if (body_.find_first_not_of(" \t\r\n", pos_) == std::string_view::npos) EndsEarly();
    std::size_t end = body_.find('\n', pos_);
    if (end == std::string_view::npos) end = body_.size();
    std::string_view line = body_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    SplitBlanks(line, &tokens_);
    next_ = 0;
    if (tokens_.empty()) Refuse(Where() + "blank line");
  }

  double Read(PlyType type) {
    if (next_ >= tokens_.size()) Refuse(Where() + "fewer values than its properties declare");
    const std::string_view token = tokens_[next_++];
    double value = 0.0;
    long long integer = 0;
    if (PlyIsReal(type) ? ParseFinite(token, &value)
                        : ParseInteger(token, &integer) && integer >= PlyRange(type).first &&
                              integer <= PlyRange(type).second) {
      return PlyIsReal(type) ? value : static_cast<double>(integer);
    }
    Refuse(Where() + Quoted(token) + " is not " +
           (PlyIsReal(type) ? std::string("a finite number")
                            : "an integer of type " + std::string(PlyTypeNameOf(type))));
  }

  void EndElement() {
    if (next_ != tokens_.size()) Refuse(Where() + "more values than its properties declare");
  }

  void End() {
    int line = line_ + 1;
    for (std::size_t i = pos_; i < body_.size(); ++i) {
      if (!IsBlank(body_[i]) && body_[i] != '\r' && body_[i] != '\n') {
        Refuse("PLY line " + std::to_string(line) + ": data after the last element");
      }
      line += body_[i] == '\n';
    }
  }

  std::string Where() const {
    return "PLY line " + std::to_string(line_) + " (" + element_->name + " " +
           std::to_string(index_) + "): ";
  }

  [[noreturn]] void EndsEarly() const {
    Refuse("PLY data ends after " + std::to_string(index_) + " of " +
           std::to_string(element_->count) + " " + element_->name + " elements");
  }

 private:
  std::string_view body_;
  std::size_t pos_ = 0;
  int line_;
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
};

/// The data of a binary PLY: values back to back in the header's byte order.
class PlyBinaryReader {
 public:
  PlyBinaryReader(std::string_view body, std::size_t offset, bool big_endian)
      : body_(body), offset_(offset), swap_(big_endian != HostIsBigEndian()) {}

  void BeginElement(const PlyElement& element, long long index) {
    element_ = &element;
    index_ = index;
    start_ = pos_;
    if (pos_ >= body_.size()) EndsEarly();
  }

  double Read(PlyType type) {
    const std::size_t size = PlySize(type);
    if (body_.size() - pos_ < size) EndsEarly();
    unsigned char bytes[8];
    std::memcpy(bytes, body_.data() + pos_, size);
    pos_ += size;
    if (swap_) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::kInt8:
        return Decode<std::int8_t>(bytes);
      case PlyType::kUInt8:
        return Decode<std::uint8_t>(bytes);
      case PlyType::kInt16:
        return Decode<std::int16_t>(bytes);
      case PlyType::kUInt16:
        return Decode<std::uint16_t>(bytes);
      case PlyType::kInt32:
        return Decode<std::int32_t>(bytes);
      case PlyType::kUInt32:
        return Decode<std::uint32_t>(bytes);
      case PlyType::kFloat32:
        return Finite(Decode<float>(bytes));
      case PlyType::kFloat64:
        return Finite(Decode<double>(bytes));
    }
    return 0.0;
  }

  void EndElement() {}
  void End() {}  // bytes after the last element are not read

  std::string Where() const {
    return "PLY " + element_->name + " " + std::to_string(index_) + " (from byte " +
           std::to_string(offset_ + start_) + "): ";
  }

  [[noreturn]] void EndsEarly() const {
    Refuse("PLY data ends in " + element_->name + " " + std::to_string(index_) + " of " +
           std::to_string(element_->count) + " (the header declares more than the file holds)");
  }

 private:
  static bool HostIsBigEndian() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }
  template <class T>
  static double Decode(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof value);
    return static_cast<double>(value);
  }
  double Finite(double value) const {
    if (!std::isfinite(value)) Refuse(Where() + "a value is not finite");
    return value;
  }

  std::string_view body_;
  std::size_t offset_;
  bool swap_;
  std::size_t pos_ = 0;
  std::size_t start_ = 0;  ///< of the current element
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
};

/// Reads every element the header declares, checking each face's vertex indices
/// (at least three, each naming a vertex) and its texcoord list, if any (two
/// numbers per corner: assimp reads as many corners as the list implies).
template <class Reader>
void CheckPlyData(const PlyHeader& header, Reader& in) {
  long long vertices = 0;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") vertices = e.count;
    const bool face = e.name == "face";
    for (long long k = 0; k < e.count; ++k) {
      in.BeginElement(e, k);
      long long corners = 0, texcoords = -1;
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          in.Read(p.type);
          continue;
        }
        const double length = in.Read(p.count_type);
        if (length < 0) Refuse(in.Where() + "list " + p.name + " has a negative length");
        const bool indices = face && IsVertexIndexList(p.name);
        if (indices && length < 3) {
          Refuse(in.Where() + "a face needs at least 3 vertex indices, not " +
                 std::to_string(static_cast<long long>(length)));
        }
        for (double i = 0; i < length; ++i) {
          const double value = in.Read(p.type);
          if (indices && (value < 0 || value >= static_cast<double>(vertices))) {
            Refuse(in.Where() + "vertex index " + std::to_string(static_cast<long long>(value)) +
                   " is not below the vertex count " + std::to_string(vertices));
          }
        }
        if (indices) corners = static_cast<long long>(length);
        if (face && p.name == "texcoord") texcoords = static_cast<long long>(length);
      }
      if (texcoords >= 0 && texcoords != 2 * corners) {
        Refuse(in.Where() + "texcoord holds " + std::to_string(texcoords) + " numbers for " +
               std::to_string(corners) + " corners (two per corner)");
      }
      in.EndElement();
    }
  }
  in.End();
}

void ScreenPly(std::string_view data) {
  const PlyHeader header = ParsePlyHeader(data);
  const std::string_view body = data.substr(header.body);
  if (header.format == PlyHeader::Format::kAscii) {
    PlyAsciiReader reader(body, header.lines);
    CheckPlyData(header, reader);
    return;
  }
  // After a header line ending in "\n" alone, assimp drops a first data byte 0x0A
  // (it takes it for the "\n" of a "\r\n").
  if (!header.ends_in_crlf && !body.empty() && body.front() == '\n') {
    Refuse(
        "PLY data: the first byte is 0x0A, which assimp drops after an end_header line "
        "ending in \\n (end the header lines with \\r\\n)");
  }
  PlyBinaryReader reader(body, header.body, header.format == PlyHeader::Format::kBinaryBigEndian);
  CheckPlyData(header, reader);
}

// --- OFF -------------------------------------------------------------------

/// assimp reads OFF data lines into a 4096-byte buffer (terminator included).
constexpr std::size_t kMaxOffLineBytes = 4095;
/// assimp's OFF reader drops faces of more corners.
constexpr long long kMaxOffCorners = 9;

// assimp's OFF reader: a header of counts, then one line per vertex and one per
// face, lines ending at any run of \r, \n and \f (so blank lines do not count).
void ScreenOff(std::string_view data) {
  if (data.find('\0') != std::string_view::npos) Refuse("OFF: a NUL byte (not a text file)");
  std::size_t pos = 0;
  int line = 1;  // of data[pos]
  auto at_line = [](int n) { return "OFF line " + std::to_string(n) + ": "; };
  // Header: blanks, line ends and '#' comments between tokens, as in assimp.
  auto skip_space = [&] {
    for (;;) {
      while (pos < data.size() && (IsBlank(data[pos]) || data[pos] == '\r' || data[pos] == '\n')) {
        line += data[pos++] == '\n';
      }
      if (pos >= data.size() || data[pos] != '#') return;
      while (pos < data.size() && data[pos] != '\n') ++pos;
    }
  };
  auto next_token = [&] {
    skip_space();
    const std::size_t start = pos;
    while (pos < data.size() && !IsBlank(data[pos]) && data[pos] != '\r' && data[pos] != '\n' &&
           data[pos] != '#') {
      ++pos;
    }
    return data.substr(start, pos - start);
  };
  std::string_view magic = next_token();
  bool has[3] = {false, false, false};  // texture coordinates, colour, normal
  const std::string_view prefixes[3] = {"ST", "C", "N"};
  for (int i = 0; i < 3; ++i) {
    has[i] = magic.substr(0, prefixes[i].size()) == prefixes[i];
    if (has[i]) magic.remove_prefix(prefixes[i].size());
  }
  // Numbers on a vertex line: x y z, then nx ny nz, a colour and u v; assimp
  // reads a colour as four numbers.
  const std::size_t min_numbers = 3 + (has[2] ? 3 : 0) + (has[1] ? 4 : 0) + (has[0] ? 2 : 0);
  if (magic.substr(0, 3) != "OFF") {
    Refuse(at_line(line) +
           "expected the keyword [ST][C][N]OFF (4OFF and nOFF are not read), "
           "found " +
           Quoted(magic));
  }
  magic.remove_prefix(3);
  // Counts of vertices, faces and edges; the vertex count may follow OFF directly.
  long long counts[3];
  for (int i = 0; i < 3; ++i) {
    const std::string_view token = i == 0 && !magic.empty() ? magic : next_token();
    if (!ParseInteger(token, &counts[i]) || counts[i] < 0 || counts[i] > kMaxPlyCount) {
      Refuse(at_line(line) + "expected the vertex, face and edge counts, found " + Quoted(token));
    }
  }
  const long long vertices = counts[0], faces = counts[1];
  if (vertices == 0 || faces == 0) Refuse("OFF: the header counts no vertices or no faces");
  skip_space();
  auto is_end = [](char c) { return c == '\r' || c == '\n' || c == '\f'; };
  std::string_view text;
  int text_line = 0;
  std::vector<std::string_view> t;
  auto next_line = [&] {
    if (pos >= data.size()) return false;
    const std::size_t start = pos;
    text_line = line;
    while (pos < data.size() && !is_end(data[pos])) ++pos;
    text = data.substr(start, pos - start);
    while (pos < data.size() && is_end(data[pos])) line += data[pos++] == '\n';
    if (text.size() > kMaxOffLineBytes) {
      Refuse(at_line(text_line) + "longer than " + std::to_string(kMaxOffLineBytes) + " bytes");
    }
    return true;
  };
  for (long long v = 0; v < vertices; ++v) {
    if (!next_line()) {
      Refuse("OFF: the file ends after " + std::to_string(v) + " of " + std::to_string(vertices) +
             " vertices");
    }
    SplitBlanks(text, &t);
    auto where = [&] { return at_line(text_line) + "vertex " + std::to_string(v) + ": "; };
    if (t.size() < min_numbers) {
      Refuse(where() + "expected at least " + std::to_string(min_numbers) + " numbers");
    }
    for (const std::string_view token : t) {
      double value;
      if (!ParseFinite(token, &value)) Refuse(where() + Quoted(token) + " is not a finite number");
    }
  }
  for (long long f = 0; f < faces; ++f) {
    if (!next_line()) {
      Refuse("OFF: the file ends after " + std::to_string(f) + " of " + std::to_string(faces) +
             " faces");
    }
    SplitBlanks(text, &t);
    auto where = [&] { return at_line(text_line) + "face " + std::to_string(f) + ": "; };
    long long corners = 0;
    if (t.empty() || !ParseInteger(t[0], &corners) || corners < 3 || corners > kMaxOffCorners) {
      Refuse(where() + "expected a corner count in 3.." + std::to_string(kMaxOffCorners) +
             ", found " + Quoted(t.empty() ? std::string_view() : t[0]));
    }
    if (static_cast<long long>(t.size()) < 1 + corners) {
      Refuse(where() + "fewer than " + std::to_string(corners) + " vertex indices");
    }
    for (std::size_t i = 1; i < t.size(); ++i) {
      long long index = 0;
      double value;
      if (static_cast<long long>(i) <= corners) {
        if (!ParseInteger(t[i], &index) || index < 0 || index >= vertices) {
          Refuse(where() + "vertex index " + Quoted(t[i]) + " is not in 0.." +
                 std::to_string(vertices - 1));
        }
      } else if (!ParseFinite(t[i], &value)) {  // a colour may follow
        Refuse(where() + Quoted(t[i]) + " is not a finite number");
      }
    }
  }
}

/// Refuses a file that assimp would not read by its extension, and a PLY or OFF
/// file that fails its screen.
void ScreenMeshFile(const std::string& path, const Assimp::Importer& importer) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // Without an extension it knows, assimp guesses the format from the content.
  if (extension.size() < 2 || !importer.IsExtensionSupported(extension.c_str())) {
    throw std::runtime_error(path + ": mesh: " +
                             (extension.size() < 2 ? std::string("no extension")
                                                   : "unknown extension " + Quoted(extension)) +
                             " (the extension names the mesh format)");
  }
  if (extension != ".ply" && extension != ".off") return;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": mesh: cannot open the file");
  std::string data;
  in.seekg(0, std::ios::end);
  data.resize(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())));
  in.seekg(0);
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  if (!in) throw std::runtime_error(path + ": mesh: cannot read the file");
  try {
    if (extension == ".ply") {
      ScreenPly(data);
    } else {
      ScreenOff(data);
    }
  } catch (const Refusal& refusal) {
    throw std::runtime_error(path + ": mesh: " + refusal.why);
  }
}

}  // namespace

TriangleMesh LoadTriangleMesh(const std::string& path, WeldReport* report) {
  Assimp::Importer importer;
  ScreenMeshFile(path, importer);
  // ValidateDataStructure runs before the other steps and turns a malformed
  // scene (a face without indices, an index past the vertices) into an error
  // where Triangulate would abort().
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "cannot read file";
    throw std::runtime_error(path + ": mesh: " + why);
  }
  std::vector<Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  AppendNodeMeshes(scene, scene->mRootNode, aiMatrix4x4(), &points, &faces);
  if (faces.empty()) throw std::runtime_error(path + ": mesh: no triangles");
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) mesh.vertices.col(i) = points[i];
  mesh.triangles.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i) mesh.triangles.col(i) = faces[i];
  WeldReport weld;
  try {
    mesh = WeldVertices(mesh, kDefaultWeldTolerance, &weld);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": mesh: " + e.what());
  }
  if (report != nullptr) {
    *report = weld;
  } else if (weld.welded > 0) {
    spdlog::warn("{}: mesh: welded {} vertices within {} of another (seams that differ by rounding)",
                 path, weld.welded, weld.tolerance);
  }
  if (mesh.triangles.cols() == 0) throw std::runtime_error(path + ": mesh: no triangles");
  return mesh;
}

TriangleMesh WeldVertices(const TriangleMesh& mesh, double relative_tolerance,
                          WeldReport* report) {
  const int n_vertices = static_cast<int>(mesh.vertices.cols());
  for (int v = 0; v < n_vertices; ++v) {
    if (!mesh.vertices.col(v).allFinite()) {
      throw std::invalid_argument("vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles(k, t);
      if (i < 0 || i >= n_vertices) {
        throw std::invalid_argument("triangle " + std::to_string(t) + " names vertex " +
                                    std::to_string(i) + " of " + std::to_string(n_vertices));
      }
    }
  }
  WeldReport local;
  WeldReport& r = report != nullptr ? *report : local;
  r = WeldReport();
  Vector3d lo = Vector3d::Zero();
  double tolerance = 0.0;
  if (n_vertices > 0) {
    lo = mesh.vertices.rowwise().minCoeff();
    const double diagonal = (mesh.vertices.rowwise().maxCoeff() - lo).norm();
    tolerance = std::max(0.0, relative_tolerance) * diagonal;
  }
  r.tolerance = tolerance;
  // Kept vertices bucketed in cubes of side `tolerance` (offset from the
  // lower corner, so cell indices stay below 1/relative_tolerance): a vertex
  // within tolerance of a kept one lies in one of the 27 cubes around it.
  using Cell = std::array<long long, 3>;
  auto cell_of = [&](const Vector3d& p) {
    Cell c{0, 0, 0};
    if (tolerance > 0.0) {
      for (int k = 0; k < 3; ++k) c[k] = static_cast<long long>(std::floor((p[k] - lo[k]) / tolerance));
    }
    return c;
  };
  std::map<Cell, std::vector<int>> kept_in_cell;
  std::map<std::tuple<double, double, double>, int> exact;  // used when tolerance == 0
  std::vector<int> remap(n_vertices);
  std::vector<Vector3d> kept;
  for (int v = 0; v < n_vertices; ++v) {
    const Vector3d p = mesh.vertices.col(v);
    int found = -1;
    if (tolerance > 0.0) {
      const Cell c = cell_of(p);
      double best = tolerance * tolerance;
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
          for (long long dz = -1; dz <= 1; ++dz) {
            auto it = kept_in_cell.find(Cell{c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == kept_in_cell.end()) continue;
            for (int k : it->second) {
              const double d2 = (kept[k] - p).squaredNorm();
              if (d2 <= best && (found < 0 || k < found || d2 < best)) {
                best = d2;
                found = k;
              }
            }
          }
        }
      }
      if (found < 0) {
        found = static_cast<int>(kept.size());
        kept.push_back(p);
        kept_in_cell[c].push_back(found);
      } else if (kept[found] == p) {
        ++r.merged_exact;
      } else {
        ++r.welded;
      }
    } else {
      auto [it, inserted] = exact.emplace(std::make_tuple(p.x(), p.y(), p.z()),
                                          static_cast<int>(kept.size()));
      if (inserted) {
        kept.push_back(p);
      } else {
        ++r.merged_exact;
      }
      found = it->second;
    }
    remap[v] = found;
  }
  std::vector<Eigen::Vector3i> faces;
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3i f(remap[mesh.triangles(0, t)], remap[mesh.triangles(1, t)],
                            remap[mesh.triangles(2, t)]);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++r.dropped_triangles;
      continue;
    }
    faces.push_back(f);
  }
  TriangleMesh out;
  out.vertices.resize(3, static_cast<int>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) out.vertices.col(i) = kept[i];
  out.triangles.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i) out.triangles.col(i) = faces[i];
  return out;
}

std::string DescribeClosednessDefect(const TriangleMesh& mesh) {
  // Directed edge (a, b) -> count; a closed oriented manifold uses each directed
  // edge once and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{mesh.triangles(k, t), mesh.triangles((k + 1) % 3, t)}];
    }
  }
  for (const auto& [edge, count] : directed) {
    std::ostringstream where;
    where << "edge (" << edge.first << ", " << edge.second << ")";
    if (count > 1) {
      return "non-manifold or inconsistently oriented surface: " + where.str() +
             " is traversed " + std::to_string(count) + " times in one direction";
    }
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end()) {
      return "open surface (not closed): " + where.str() + " belongs to one triangle only";
    }
  }
  return "";
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh) {
  MassProperties props;
  double six_volume = 0.0;
  Vector3d weighted = Vector3d::Zero();
  // Tetrahedra from a reference point inside the bounding box reduce round-off.
  const Vector3d ref = 0.5 * (mesh.vertices.rowwise().minCoeff() +
                              mesh.vertices.rowwise().maxCoeff());
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    const Vector3d a = mesh.vertices.col(mesh.triangles(0, t)) - ref;
    const Vector3d b = mesh.vertices.col(mesh.triangles(1, t)) - ref;
    const Vector3d c = mesh.vertices.col(mesh.triangles(2, t)) - ref;
    const double v6 = a.dot(b.cross(c));
    six_volume += v6;
    weighted += v6 * (a + b + c) / 4.0;
  }
  props.volume = six_volume / 6.0;
  props.centroid = six_volume != 0.0 ? Vector3d(weighted / six_volume + ref) : ref;
  return props;
}

void FlipTriangles(TriangleMesh* mesh) {
  mesh->triangles.row(1).swap(mesh->triangles.row(2));
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X,
                           const Eigen::Vector3d& scale) {
  TriangleMesh out = mesh;
  for (int v = 0; v < out.vertices.cols(); ++v) {
    out.vertices.col(v) = X * Vector3d(mesh.vertices.col(v).cwiseProduct(scale));
  }
  return out;
}

// ---------------------------------------------------------------------------
// Closest point queries.

struct MeshDistanceField::Impl {
  struct Node {
    Eigen::Vector3d lo, hi;
    int left = -1, right = -1;  // children; -1 for a leaf
    int begin = 0, end = 0;     // triangle range in order for a leaf
  };
  std::vector<Vector3d> a, b, c;            // triangle corners
  std::vector<Vector3d> face_normal;        // outward unit normals
  std::vector<std::array<Vector3d, 3>> edge_normal;    // edge k = (corner k, k+1)
  std::vector<std::array<Vector3d, 3>> vertex_normal;  // at corner k
  std::vector<int> order;
  std::vector<Node> nodes;

  int Build(int begin, int end, const std::vector<Vector3d>& centers) {
    Node node;
    node.lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    for (int i = begin; i < end; ++i) {
      const int t = order[i];
      for (const Vector3d* p : {&a[t], &b[t], &c[t]}) {
        node.lo = node.lo.cwiseMin(*p);
        node.hi = node.hi.cwiseMax(*p);
      }
    }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin <= 4) {
      nodes[id].begin = begin;
      nodes[id].end = end;
      return id;
    }
    Eigen::Index axis;
    (node.hi - node.lo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int x, int y) { return centers[x][axis] < centers[y][axis]; });
    const int left = Build(begin, mid, centers);
    const int right = Build(mid, end, centers);
    nodes[id].left = left;
    nodes[id].right = right;
    return id;
  }

  static double BoxDistanceSq(const Node& n, const Vector3d& p) {
    const Vector3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
    return d.squaredNorm();
  }

  // Closest point on triangle t (Ericson, Real-Time Collision Detection 5.1.5);
  // *feature: 0..2 vertex k, 3..5 edge k-3, 6 face.
  Vector3d ClosestOnTriangle(int t, const Vector3d& p, int* feature) const {
    const Vector3d& A = a[t];
    const Vector3d& B = b[t];
    const Vector3d& C = c[t];
    const Vector3d ab = B - A, ac = C - A, ap = p - A;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) { *feature = 0; return A; }
    const Vector3d bp = p - B;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) { *feature = 1; return B; }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      *feature = 3;
      return A + d1 / (d1 - d3) * ab;
    }
    const Vector3d cp = p - C;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) { *feature = 2; return C; }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      *feature = 5;
      return A + d2 / (d2 - d6) * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
      *feature = 4;
      return B + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (C - B);
    }
    *feature = 6;
    const double denom = 1.0 / (va + vb + vc);
    return A + ab * (vb * denom) + ac * (vc * denom);
  }

  const Vector3d& FeatureNormal(int t, int feature) const {
    if (feature < 3) return vertex_normal[t][feature];
    if (feature < 6) return edge_normal[t][feature - 3];
    return face_normal[t];
  }

  bool Query(const Vector3d& p, double max_distance, SurfacePoint* out) const {
    double best_sq = max_distance * max_distance;
    int best_t = -1, best_feature = 6;
    Vector3d best_point = Vector3d::Zero();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes[stack[--top]];
      if (BoxDistanceSq(n, p) > best_sq) continue;
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i) {
          int feature;
          const Vector3d q = ClosestOnTriangle(order[i], p, &feature);
          const double d_sq = (q - p).squaredNorm();
          if (d_sq <= best_sq) {
            best_sq = d_sq;
            best_t = order[i];
            best_feature = feature;
            best_point = q;
          }
        }
        continue;
      }
      const double dl = BoxDistanceSq(nodes[n.left], p);
      const double dr = BoxDistanceSq(nodes[n.right], p);
      // Push the farther child first so the nearer one is visited first.
      if (dl < dr) {
        stack[top++] = n.right;
        stack[top++] = n.left;
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
    if (best_t < 0) return false;
    const Vector3d& outward = FeatureNormal(best_t, best_feature);
    const double distance = std::sqrt(best_sq);
    const bool outside = (p - best_point).dot(outward) >= 0.0;
    out->position = best_point;
    out->triangle = best_t;
    out->signed_distance = outside ? distance : -distance;
    // The inward normal: along the separating direction when clearly off the
    // surface (exact at edges and corners), else the feature's pseudo-normal.
    if (distance > 1e-9) {
      const Vector3d dir = (best_point - p) / distance;
      out->normal = outside ? dir : Vector3d(-dir);
    } else {
      out->normal = -outward;
    }
    if (distance > 1e-9 && best_feature == 6) out->normal = -face_normal[best_t];
    return true;
  }
};

MeshDistanceField::MeshDistanceField(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const int n_tri = static_cast<int>(mesh.triangles.cols());
  const int n_vert = static_cast<int>(mesh.vertices.cols());
  std::vector<Vector3d> vertex_sum(n_vert, Vector3d::Zero());
  std::map<std::pair<int, int>, Vector3d> edge_sum;
  std::vector<Vector3d> centers(n_tri);
  m.a.resize(n_tri);
  m.b.resize(n_tri);
  m.c.resize(n_tri);
  m.face_normal.resize(n_tri);
  for (int t = 0; t < n_tri; ++t) {
    const int i[3] = {mesh.triangles(0, t), mesh.triangles(1, t), mesh.triangles(2, t)};
    const Vector3d p[3] = {mesh.vertices.col(i[0]), mesh.vertices.col(i[1]),
                           mesh.vertices.col(i[2])};
    m.a[t] = p[0];
    m.b[t] = p[1];
    m.c[t] = p[2];
    centers[t] = (p[0] + p[1] + p[2]) / 3.0;
    Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::UnitZ();
    m.face_normal[t] = n;
    for (int k = 0; k < 3; ++k) {
      const Vector3d e1 = (p[(k + 1) % 3] - p[k]).normalized();
      const Vector3d e2 = (p[(k + 2) % 3] - p[k]).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      vertex_sum[i[k]] += angle * n;
      const auto key = std::minmax(i[k], i[(k + 1) % 3]);
      // (Eigen vectors are not zeroed by value-initialisation: insert Zero explicitly.)
      edge_sum.try_emplace({key.first, key.second}, Vector3d::Zero()).first->second += n;
    }
  }
  m.edge_normal.resize(n_tri);
  m.vertex_normal.resize(n_tri);
  auto unit = [](const Vector3d& v, const Vector3d& fallback) {
    return v.norm() > 1e-12 ? Vector3d(v.normalized()) : fallback;
  };
  for (int t = 0; t < n_tri; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v0 = mesh.triangles(k, t), v1 = mesh.triangles((k + 1) % 3, t);
      const auto key = std::minmax(v0, v1);
      m.edge_normal[t][k] = unit(edge_sum[{key.first, key.second}], m.face_normal[t]);
      m.vertex_normal[t][k] = unit(vertex_sum[v0], m.face_normal[t]);
    }
  }
  m.order.resize(n_tri);
  std::iota(m.order.begin(), m.order.end(), 0);
  if (n_tri > 0) m.Build(0, n_tri, centers);
}

MeshDistanceField::~MeshDistanceField() = default;

SurfacePoint MeshDistanceField::Closest(const Eigen::Vector3d& query) const {
  SurfacePoint result;
  impl_->Query(query, std::numeric_limits<double>::infinity(), &result);
  return result;
}

bool MeshDistanceField::ClosestWithin(const Eigen::Vector3d& query, double max_distance,
                                      SurfacePoint* result) const {
  return impl_->Query(query, max_distance, result);
}

}  // namespace cograsp
