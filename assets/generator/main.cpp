// glance-make-demo: writes the project's demo skeleton, motions, environments and scenes.
//   glance-make-demo <folder>     (the committed copy lives in assets/demo)

#include <cstdio>
#include <filesystem>
#include <string>

#include "assets/generator/demo_files.h"
#include "core/io/file_io.h"

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: glance-make-demo <folder>\n");
    return 2;
  }
  const std::string folder = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    std::fprintf(stderr, "glance-make-demo: cannot create %s: %s\n", folder.c_str(),
                 ec.message().c_str());
    return 1;
  }
  glance::Expected<std::vector<glance::demo::DemoFile>> files = glance::demo::make_demo_files();
  if (!files) {
    std::fprintf(stderr, "glance-make-demo: %s\n", files.error().str().c_str());
    return 1;
  }
  for (const glance::demo::DemoFile& file : *files) {
    const std::string path = folder + "/" + file.name;
    glance::Expected<void> written = glance::write_file_atomic(path, file.text);
    if (!written) {
      std::fprintf(stderr, "glance-make-demo: %s\n", written.error().str().c_str());
      return 1;
    }
  }
  return 0;
}
