// libFuzzer target: the mesh loader (LoadTriangleMesh through assimp, then the
// weld, the closedness check and, for closed meshes, the object model). The
// first byte picks the file type (STL, OBJ, PLY, OFF); the rest is the file.
// Any input gives a mesh or a std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "cograsp/model/mesh.h"
#include "cograsp/model/object.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off"};
  const std::string path =
      cograsp::fuzz::WriteScratch(std::string("fuzz_mesh") + kExtensions[data[0] % 4], data + 1,
                                  size - 1);
  try {
    cograsp::WeldReport report;
    cograsp::TriangleMesh mesh = cograsp::LoadTriangleMesh(path, &report);
    if (cograsp::DescribeClosednessDefect(mesh).empty() && mesh.vertices.cols() < 5000) {
      (void)cograsp::Object("fuzz", std::move(mesh), path);
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
