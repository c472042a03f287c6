// The fuzz test's guard against a hang and a crash (tests/test_fuzz_readers.cc): a hang
// must fail the test, naming its input, not stall it until ctest's timeout; a crash, which
// ends the test anyway, names its input too.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace graindamp::testing
{
  // What a crash prints: the input being read (a signal handler can only write what is
  // ready). On its own stack, so that a stack overflow is reported too.
  inline char crash_note[4096] = "";

  inline void
  report_crash(const int signal)
  {
    const ssize_t written = write(STDERR_FILENO, crash_note, std::strlen(crash_note));
    static_cast<void>(written);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }

  inline void
  report_crashes()
  {
    static std::vector<char> stack(1 << 16);
    stack_t                  alternate{};
    alternate.ss_sp   = stack.data();
    alternate.ss_size = stack.size();
    sigaltstack(&alternate, nullptr);
    struct sigaction action
    {};
    action.sa_handler = report_crash;
    action.sa_flags   = SA_ONSTACK;
    for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
      sigaction(signal, &action, nullptr);
  }

  // Ends the program, naming the input, when one input takes `hang_seconds`: a hang must fail
  // the test, not stall it until ctest's timeout. The input is copied into `kept_folder`.
  // Names the input of a crash too.
  class Watchdog
  {
  public:
    Watchdog(const double hang_seconds, std::filesystem::path kept_folder)
      : hang_seconds_(hang_seconds)
      , kept_folder_(std::move(kept_folder))
      , thread_([this] { watch(); })
    {
      report_crashes();
    }
    ~Watchdog()
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_ = true;
      }
      wake_.notify_all();
      thread_.join();
    }
    void
    start(const std::string &what, const std::filesystem::path &input)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      what_ = what, input_ = input, started_ = std::chrono::steady_clock::now(), busy_ = true;
      std::snprintf(crash_note,
                    sizeof crash_note,
                    "FuzzReaders: crashed on %s; the input is %s\n",
                    what.c_str(),
                    input.c_str());
    }
    void
    stop()
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = false;
    }

  private:
    void
    watch()
    {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!finished_)
        {
          wake_.wait_for(lock, std::chrono::milliseconds(200));
          const std::chrono::duration<double> taken = std::chrono::steady_clock::now() - started_;
          if (busy_ && taken.count() > hang_seconds_)
            {
              std::error_code ignored;
              std::filesystem::create_directories(kept_folder_, ignored);
              const auto kept = kept_folder_ / ("hang" + input_.extension().string());
              std::filesystem::copy_file(input_,
                                         kept,
                                         std::filesystem::copy_options::overwrite_existing,
                                         ignored);
              std::fprintf(stderr,
                           "FuzzReaders: hang (over %g s): %s; the input is kept in %s\n",
                           hang_seconds_,
                           what_.c_str(),
                           kept.c_str());
              std::abort();
            }
        }
    }

    const double                          hang_seconds_;
    const std::filesystem::path           kept_folder_;
    std::mutex                            mutex_;
    std::condition_variable               wake_;
    std::string                           what_;
    std::filesystem::path                 input_;
    std::chrono::steady_clock::time_point started_;
    bool                                  busy_ = false, finished_ = false;
    std::thread                           thread_;
  };

} // namespace graindamp::testing
