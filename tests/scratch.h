// A scratch folder of this test process: ctest runs tests in parallel, so a fixed name in
// /tmp would be shared by tests running at the same time (one writing a file while another
// truncates it). Each process gets its own folder, removed when the process ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace graindamp::testing
{
  inline const std::filesystem::path &
  scratch_folder()
  {
    struct Folder
    {
      std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("graindamp-test-" + std::to_string(getpid()));
      Folder()
      {
        std::filesystem::create_directories(path);
      }
      ~Folder()
      {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
      }
    };
    static const Folder folder;
    return folder.path;
  }

  // `name` inside this process's scratch folder, as a string.
  inline std::string
  scratch_path(const std::string &name)
  {
    return (scratch_folder() / name).string();
  }
} // namespace graindamp::testing
