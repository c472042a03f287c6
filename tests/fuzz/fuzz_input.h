// The libFuzzer targets' input as a file, for readers that take a path: written into a
// folder of this process (under /dev/shm when there is one: no disk in the loop).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace graindamp::testing
{
  // The folder, removed when the process ends.
  struct FuzzFolder
  {
    std::filesystem::path path;
    FuzzFolder()
    {
      const std::filesystem::path shm = "/dev/shm";
      const auto                  base =
        std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
      path = base / ("graindamp-fuzz-" + std::to_string(getpid()));
      std::filesystem::create_directories(path);
    }
    ~FuzzFolder()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };

  // `data` as the file `name` of the folder; its path.
  inline std::string
  fuzz_input_file(const std::string &name, const std::uint8_t *data, const std::size_t size)
  {
    static const FuzzFolder folder;
    const std::string       path = (folder.path / name).string();
    std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    return path;
  }
} // namespace graindamp::testing
