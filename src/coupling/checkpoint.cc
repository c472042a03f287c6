#include "src/coupling/checkpoint.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "generated/build_version.h"

namespace graindamp::checkpoint
{
  namespace
  {
    const std::string magic  = "graindamp checkpoint";
    const std::string prefix = "checkpoint-", suffix = ".bin";

    // The step of a checkpoint's file name, -1 if it is not one (a temporary file, another
    // file).
    long
    step_of(const std::string &name)
    {
      if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return -1;
      const std::string digits =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
      if (digits.find_first_not_of("0123456789") != std::string::npos)
        return -1;
      return std::atol(digits.c_str());
    }

    std::string
    name_of(const long step)
    {
      char digits[32];
      std::snprintf(digits, sizeof(digits), "%010ld", step);
      return prefix + digits + suffix;
    }

    [[noreturn]] void
    fail(const std::string &what, const std::string &path)
    {
      throw std::runtime_error("checkpoint: cannot " + what + " " + path + ": " +
                               std::strerror(errno));
    }

    void
    sync_path(const std::string &path, const int flags)
    {
      const int fd = ::open(path.c_str(), flags);
      if (fd < 0)
        fail("open", path);
      if (::fsync(fd) != 0)
        {
          ::close(fd);
          fail("fsync", path);
        }
      ::close(fd);
    }

    void
    write_string(std::ostream &out, const std::string &text)
    {
      binary::write<std::size_t>(out, text.size());
      out.write(text.data(), text.size());
    }

    std::string
    read_string(std::istream &in, const std::size_t longest = 4096)
    {
      const std::size_t n = binary::read<std::size_t>(in);
      if (n > longest)
        throw std::runtime_error("not a checkpoint's header");
      std::string text(n, '\0');
      in.read(text.data(), n);
      if (!in)
        throw std::runtime_error("the checkpoint ends early");
      return text;
    }
  } // namespace

  std::string
  build_version()
  {
    return GRAINDAMP_BUILD_VERSION;
  }

  std::string
  scene_text(const ParameterSet &parameters)
  {
    std::string text;
    for (const auto &[path, value] : parameters.values())
      // Where the results go, whether they are plotted and how often the state is saved do
      // not reach the run's state: a run may continue with other values of these. (The
      // ParaView frames' interval counts: the frames written before the stop must be those
      // the continued run lists.)
      if (path != "Output/Directory" && path != "Output/Plots" &&
          path != "Output/Checkpoint interval")
        text += path + "=" + value + "\n";
    return text;
  }

  std::string
  scene_differences(const std::string &checkpoint, const std::string &here)
  {
    // path -> value of each side; a parameter one side lacks (another version's list) has
    // the value "(none)".
    const auto parse = [](const std::string &text) {
      std::map<std::string, std::string> values;
      std::istringstream                 lines(text);
      for (std::string line; std::getline(lines, line);)
        if (const auto eq = line.find('='); eq != std::string::npos)
          values[line.substr(0, eq)] = line.substr(eq + 1);
      return values;
    };
    const auto            theirs = parse(checkpoint), ours = parse(here);
    std::set<std::string> paths;
    for (const auto *side : {&theirs, &ours})
      for (const auto &entry : *side)
        paths.insert(entry.first);
    const auto value = [](const auto &side, const std::string &path) {
      const auto it = side.find(path);
      return it == side.end() ? std::string("(none)") : "'" + it->second + "'";
    };
    std::string out;
    for (const std::string &path : paths)
      if (value(theirs, path) != value(ours, path))
        out += (out.empty() ? "" : "; ") + path + " = " + value(ours, path) +
               " (the checkpoint's: " + value(theirs, path) + ")";
    return out;
  }

  void
  write_header(std::ostream &out, const Header &header)
  {
    out.write(magic.data(), magic.size());
    binary::write(out, header.format);
    write_string(out, header.build);
    write_string(out, header.scene);
    binary::write(out, header.step);
    write_string(out, header.plate_backend);
  }

  Header
  read_header(std::istream &in)
  {
    std::string found(magic.size(), '\0');
    in.read(found.data(), found.size());
    if (!in || found != magic)
      throw std::runtime_error("not a graindamp checkpoint");
    Header header;
    header.format = binary::read<int>(in);
    if (header.format != checkpoint_format)
      return header; // the rest may be laid out otherwise: resume_header() says so
    header.build         = read_string(in);
    header.scene         = read_string(in, 1 << 20);
    header.step          = binary::read<long>(in);
    header.plate_backend = read_string(in);
    return header;
  }

  std::string
  latest(const std::string &folder)
  {
    std::error_code error;
    std::string     best;
    long            best_step = -1;
    for (const auto &entry : std::filesystem::directory_iterator(folder, error))
      {
        const long step = step_of(entry.path().filename().string());
        if (step > best_step && entry.is_regular_file(error))
          best_step = step, best = entry.path().string();
      }
    return best;
  }

  Header
  resume_header(const std::string &file, const ParameterSet &parameters)
  {
    std::ifstream in(file, std::ios::binary);
    Header        header;
    try
      {
        if (!in)
          throw std::runtime_error("cannot be read");
        header = read_header(in);
      }
    catch (const std::runtime_error &e)
      {
        throw InputError("--resume", file, std::string("a checkpoint of graindamp: ") + e.what());
      }
    if (header.format != checkpoint_format)
      throw InputError("--resume",
                       file,
                       "a checkpoint of format " + std::to_string(checkpoint_format) +
                         " (this build's); it is of format " + std::to_string(header.format));
    if (header.build != build_version())
      throw InputError("--resume",
                       file,
                       "a checkpoint written by this build (" + build_version() +
                         "), which alone continues it bit for bit; it was written by '" +
                         header.build + "'");
    if (const std::string differ = scene_differences(header.scene, scene_text(parameters));
        !differ.empty())
      throw InputError("--resume",
                       file,
                       "a checkpoint of this scene with these --set values; it was written by "
                       "a run of other scene parameters: " +
                         differ);
    return header;
  }

  std::string
  write(const std::string &folder, const long step, const std::string &bytes)
  {
    const std::string path      = (std::filesystem::path(folder) / name_of(step)).string();
    const std::string temporary = path + ".tmp";
    const int         fd        = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
      fail("create", temporary);
    for (std::size_t done = 0; done < bytes.size();)
      {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
          continue;
        if (n <= 0)
          {
            ::close(fd);
            fail("write", temporary);
          }
        done += static_cast<std::size_t>(n);
      }
    if (::fsync(fd) != 0 || ::close(fd) != 0)
      fail("fsync", temporary);
    if (const char *hook = std::getenv("GRAINDAMP_TEST_KILL_IN_CHECKPOINT_AT_STEP"))
      if (std::atol(hook) == step)
        std::raise(SIGKILL);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      fail("rename to", path);
    // The rename itself is on the disk once the folder is.
    sync_path(folder, O_RDONLY | O_DIRECTORY);
    // Now that the new one is complete, the older ones can go.
    std::error_code error;
    for (const auto &entry : std::filesystem::directory_iterator(folder, error))
      {
        const long other = step_of(entry.path().filename().string());
        if (other >= 0 && other != step)
          std::filesystem::remove(entry.path(), error);
      }
    return path;
  }

  void
  remove_all(const std::string &folder)
  {
    std::error_code error;
    for (const auto &entry : std::filesystem::directory_iterator(folder, error))
      {
        std::string name = entry.path().filename().string();
        if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0)
          name.resize(name.size() - 4);
        if (step_of(name) >= 0)
          std::filesystem::remove(entry.path(), error);
      }
  }

  void
  sync_file(const std::string &path)
  {
    sync_path(path, O_RDONLY);
  }

  long
  flush_to_disk(std::ofstream &out, const std::string &path)
  {
    if (!out.is_open())
      return -1;
    out.flush();
    const long bytes = static_cast<long>(out.tellp());
    if (!out)
      throw std::runtime_error("cannot write " + path);
    sync_file(path);
    return bytes;
  }
} // namespace graindamp::checkpoint
