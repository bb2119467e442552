// libFuzzer target: the STL and OFF readers (geometry/mesh_read.cpp). Every input is read as an
// STL and as an OFF file: it must give a polygon soup whose triangles index its points and whose
// coordinates are finite and within 1e6 m, or an InvalidMesh ("read" check). Anything else (a
// crash, a sanitizer report, another exception, a hang past -timeout) is a fault.

#include "geometry/mesh_io.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void read_as(const std::string& data, const char* extension) {
  try {
    const chute::geometry::PolygonSoup soup =
        chute::geometry::parse_polygon_soup(data, extension, "fuzz", "fuzz input");
    for (const auto& t : soup.triangles)
      for (const std::size_t v : t)
        if (v >= soup.points.size())
          std::abort(); // a triangle past the points: the reader let a bad index through
    for (const auto& p : soup.points)
      for (const double x : p)
        if (!(std::abs(x) <= 1e6))
          std::abort();
  } catch (const chute::geometry::InvalidMesh& e) {
    if (e.check() != "read")
      std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  const std::string data(reinterpret_cast<const char*>(bytes), size);
  read_as(data, ".stl");
  read_as(data, ".off");
  return 0;
}
