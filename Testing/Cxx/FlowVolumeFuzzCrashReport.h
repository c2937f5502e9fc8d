// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzCrashReport.h
 * @brief The fuzz harnesses' last words: on a crash, a hang (SIGALRM) or a
 * sanitizer report, the case being run is written to stdout (with write(2),
 * safe in a signal handler) before the process dies, so a failing seed is
 * never lost.
 */
#ifndef FlowVolumeFuzzCrashReport_h
#define FlowVolumeFuzzCrashReport_h

#include <csignal>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
extern "C" void __sanitizer_set_death_callback(void (*callback)(void));
#endif

namespace fvfuzz
{

/// The case being run (set before each case) and the harness's name.
struct CrashReport
{
  char Case[2048] = "";
  const char* Prefix = "FUZZ";
};

inline CrashReport& Crash()
{
  static CrashReport report;
  return report;
}

/// "<prefix> <what> in <case>" on stdout, from a signal handler.
inline void SayCurrent(const char* what)
{
  char buf[2300];
  const int n =
    std::snprintf(buf, sizeof(buf), "\n%s %s in %s\n", Crash().Prefix, what, Crash().Case);
  if (n > 0 && write(STDOUT_FILENO, buf, static_cast<std::size_t>(n)) < 0)
  {
    return;
  }
}

inline void OnSignal(int sig)
{
  SayCurrent(sig == SIGALRM ? "HANG (time limit)" : strsignal(sig));
  signal(sig, SIG_DFL);
  if (sig == SIGALRM)
  {
    _exit(124);
  }
  raise(sig);
}

inline void OnSanitizerDeath()
{
  SayCurrent("SANITIZER REPORT");
}

/// Install the handlers (crash signals, SIGALRM, the sanitizer's death
/// callback); prefix names the harness in the report.
inline void InstallCrashReport(const char* prefix)
{
  Crash().Prefix = prefix;
  for (int sig : { SIGSEGV, SIGBUS, SIGFPE, SIGABRT, SIGALRM })
  {
    signal(sig, OnSignal);
  }
#if defined(__SANITIZE_ADDRESS__)
  __sanitizer_set_death_callback(OnSanitizerDeath);
#endif
}

} // namespace fvfuzz

#endif
