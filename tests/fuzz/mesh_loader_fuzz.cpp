// libFuzzer target: arbitrary bytes as a mesh file (STL, binary or ASCII, and OBJ/PLY/OFF by extension)
// through the loader. Bad input must end in common::InputError, never a crash, hang or other exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "common/error.h"
#include "engine/mesh/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off"};
  const std::string path =
      "/tmp/spiraldnc-fuzz-" + std::to_string(::getpid()) + kExtensions[size > 0 ? data[0] % 4 : 0];
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)engine::load_mesh(path);
  } catch (const common::InputError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
