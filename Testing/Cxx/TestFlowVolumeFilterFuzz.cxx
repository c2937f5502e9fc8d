// SPDX-License-Identifier: BSD-3-Clause
// Filter-level fuzz: vtkFlowVolumeFilter on random real VTK data objects
// and random settings (FlowVolumeFuzzInputs.h). Each case must finish within
// a time limit without crashing, and either fail cleanly (an ErrorEvent, and
// an empty output) or give a valid output: finite points and arrays, every
// cell a VTK_TETRA of 4 distinct ids in range, counts non-negative.
//
// Usage: TestFlowVolumeFilterFuzz [data dir] [cases] [first seed] [options]
//   cases       default 300 (CTest runs 400)
//   first seed  default 1; case i uses seed first + i (reproduce one case:
//               TestFlowVolumeFilterFuzz "" 1 <seed> --verbose)
//   --fork            each case in a child process: a crash or a hang is
//                     counted and the run goes on
//   --skip=s1,s2,...  seeds not run (known defects)
//   --time-limit=S    seconds per case before it counts as a hang (default
//                     10; FLOWVOLUMES_FUZZ_TIME_LIMIT)
//   --report-only     exit 0 even with failures (for classification runs)
//   --verbose         one line per case
// Any failure fails the test unless --report-only.
#include "FlowVolumeFuzzCrashReport.h"
#include "FlowVolumeFuzzInputs.h"
#include "FlowVolumeTestUtilities.h"

#include <vtkAbstractArray.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
// Text of VTK errors and warnings not sent to an observer (the executive's
// "returned failure", VTK's own classes): kept, not printed.
class QuietOutput : public vtkOutputWindow
{
public:
  static QuietOutput* New() { return new QuietOutput; }
  void DisplayText(const char* t) override { this->Last = t ? t : ""; }
  void DisplayErrorText(const char* t) override { this->DisplayText(t); }
  void DisplayWarningText(const char* t) override { this->DisplayText(t); }
  void DisplayGenericWarningText(const char* t) override { this->DisplayText(t); }
  void DisplayDebugText(const char* t) override { this->DisplayText(t); }
  std::string Last;
};

// In a child (--fork): where the description goes, before the case runs.
int DescriptionFd = -1;

enum Outcome
{
  BUILT = 0,
  REFUSED = 1,
  EMPTY = 2,   // no error, no cells
  INVALID = 3, // a check failed
  CRASH = 4,
  HANG = 5,
  SLOW = 6 // over the limit, measured in-process
};
const char* OutcomeName[] = { "built", "refused", "empty", "invalid-output", "crash", "hang",
  "slow" };

bool FiniteArray(vtkAbstractArray* aa)
{
  auto* a = vtkDataArray::SafeDownCast(aa);
  if (!a)
  {
    return true;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(
          a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents())))
    {
      return false;
    }
  }
  return true;
}

std::string CheckAttributes(vtkFieldData* fd, const char* where, vtkIdType tuples)
{
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    const std::string name =
      std::string(where) + " array '" + (a->GetName() ? a->GetName() : "") + "'";
    if (!FiniteArray(a))
    {
      return name + " not finite";
    }
    if (tuples >= 0 && a->GetNumberOfTuples() != tuples)
    {
      return name + " has " + std::to_string(a->GetNumberOfTuples()) + " tuples, not " +
        std::to_string(tuples);
    }
  }
  return std::string();
}

/// Empty when the output is a valid flow volume.
std::string CheckOutput(vtkUnstructuredGrid* ug, vtkPolyData* seed)
{
  const vtkIdType np = ug->GetNumberOfPoints();
  if (np > 0 && !FiniteArray(ug->GetPoints()->GetData()))
  {
    return "points not finite";
  }
  vtkCellArray* cells = ug->GetCells();
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    if (ug->GetCellType(c) != VTK_TETRA)
    {
      return "cell " + std::to_string(c) + " is type " + std::to_string(ug->GetCellType(c));
    }
    const vtkIdType* ids;
    vtkIdType n;
    cells->GetCellAtId(c, n, ids);
    if (n != 4)
    {
      return "tet " + std::to_string(c) + " has " + std::to_string(n) + " ids";
    }
    std::set<vtkIdType> distinct(ids, ids + 4);
    if (distinct.size() != 4)
    {
      return "tet " + std::to_string(c) + " repeats an id";
    }
    for (int k = 0; k < 4; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        return "tet " + std::to_string(c) + " id " + std::to_string(ids[k]) + " of " +
          std::to_string(np) + " points";
      }
    }
  }
  std::string e = CheckAttributes(ug->GetPointData(), "point", np);
  if (e.empty())
  {
    e = CheckAttributes(ug->GetCellData(), "cell", ug->GetNumberOfCells());
  }
  if (e.empty())
  {
    e = CheckAttributes(ug->GetFieldData(), "field", -1);
  }
  if (!e.empty())
  {
    return e;
  }
  vtkFieldData* fd = ug->GetFieldData();
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = fd->GetArray(i);
    if (a && a->GetName() && std::string(a->GetName()) != "SeedNormal" &&
      a->GetNumberOfValues() > 0 && a->GetComponent(0, 0) < 0)
    {
      return std::string("count '") + a->GetName() + "' negative";
    }
  }
  if (seed && seed->GetNumberOfPoints() > 0 && !FiniteArray(seed->GetPoints()->GetData()))
  {
    return "seed output points not finite";
  }
  return std::string();
}

struct Result
{
  Outcome What = BUILT;
  std::string Text; // error or failed check
  double Seconds = 0.0;
};

/// Runs one case in this process.
Result RunCase(std::uint64_t seed, bool verbose)
{
  Result res;
  std::string desc;
  std::snprintf(fvfuzz::Crash().Case, sizeof(fvfuzz::Crash().Case), "seed %llu (making the input)",
    static_cast<unsigned long long>(seed));
  auto fv = fvfuzz::MakeCase(seed, desc);
  std::snprintf(fvfuzz::Crash().Case, sizeof(fvfuzz::Crash().Case), "seed %llu: %s",
    static_cast<unsigned long long>(seed), desc.c_str());
  if (DescriptionFd >= 0)
  {
    const std::string line = desc + "\n";
    if (write(DescriptionFd, line.data(), line.size()) < 0)
    {
      _exit(3);
    }
  }
  vtkNew<fvtest::Messages> obs;
  obs->Watch(fv);
  const auto t0 = std::chrono::steady_clock::now();
  fv->Update();
  res.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkUnstructuredGrid* out = fv->GetOutput();
  if (obs->Errors)
  {
    res.What = REFUSED;
    res.Text = obs->Text;
    if (out->GetNumberOfCells() != 0 || out->GetNumberOfPoints() != 0)
    {
      res.What = INVALID;
      res.Text = "an error (" + obs->Text + ") left " + std::to_string(out->GetNumberOfCells()) +
        " cells, " + std::to_string(out->GetNumberOfPoints()) + " points";
    }
  }
  else
  {
    res.Text = CheckOutput(out, vtkPolyData::SafeDownCast(fv->GetOutputDataObject(1)));
    res.What = !res.Text.empty() ? INVALID : out->GetNumberOfCells() ? BUILT : EMPTY;
  }
  if (verbose)
  {
    std::printf("seed %llu %s %.3fs %s | %s\n", static_cast<unsigned long long>(seed),
      OutcomeName[res.What], res.Seconds, desc.c_str(), res.Text.c_str());
  }
  return res;
}

/// The error text without numbers, for the summary's buckets.
std::string Bucket(const std::string& text)
{
  // VTK's text: "ERROR: In file, line N\nclass (0x...): message".
  const std::size_t at = text.find("): ");
  const std::string s = at == std::string::npos ? text : text.substr(at + 3);
  std::string b;
  for (std::size_t i = 0; i < s.size() && s[i] != '\n'; ++i)
  {
    if (s[i] >= '0' && s[i] <= '9')
    {
      while (i + 1 < s.size() && std::strchr("0123456789.eE+-", s[i + 1]))
      {
        ++i;
      }
      b += '#';
      continue;
    }
    b += s[i];
  }
  return b.substr(0, 110);
}

/// Runs one case in a child: the outcome and text come back through a pipe.
Result ForkCase(std::uint64_t seed, bool verbose, int limit, std::string& desc)
{
  Result res;
  int fd[2];
  if (pipe(fd) != 0)
  {
    res.What = CRASH;
    res.Text = "pipe failed";
    return res;
  }
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    DescriptionFd = fd[1];
    alarm(static_cast<unsigned>(limit));
    Result r = RunCase(seed, verbose);
    std::string msg = std::to_string(static_cast<int>(r.What)) + " " + r.Text;
    if (write(fd[1], msg.data(), msg.size()) < 0)
    {
      _exit(3);
    }
    close(fd[1]);
    std::fflush(stdout);
    _exit(0);
  }
  close(fd[1]);
  std::string msg;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd[0], buf, sizeof(buf))) > 0)
  {
    msg.append(buf, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  const std::size_t nl = msg.find('\n');
  desc = nl == std::string::npos ? "(the input generator crashed)" : msg.substr(0, nl);
  msg = nl == std::string::npos ? "" : msg.substr(nl + 1);
  int status = 0;
  waitpid(pid, &status, 0);
  res.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !msg.empty())
  {
    res.What = static_cast<Outcome>(std::atoi(msg.c_str()));
    const std::size_t sp = msg.find(' ');
    res.Text = sp == std::string::npos ? "" : msg.substr(sp + 1);
  }
  else if ((WIFEXITED(status) && WEXITSTATUS(status) == 124) ||
    (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM))
  {
    res.What = HANG;
    res.Text = "over " + std::to_string(limit) + " s";
  }
  else
  {
    res.What = CRASH;
    res.Text = WIFSIGNALED(status) ? std::string("signal ") + strsignal(WTERMSIG(status))
                                   : "exit " + std::to_string(WEXITSTATUS(status));
  }
  return res;
}
}

int TestFlowVolumeFilterFuzz(int argc, char* argv[])
{
  int cases = argc > 2 && argv[2][0] != '-' ? std::atoi(argv[2]) : 300;
  const std::uint64_t first =
    argc > 3 && argv[3][0] != '-' ? std::strtoull(argv[3], nullptr, 10) : 1;
  bool fork = false, reportOnly = false, verbose = false;
  int limit = 10;
  if (const char* env = std::getenv("FLOWVOLUMES_FUZZ_TIME_LIMIT"))
  {
    limit = std::atoi(env);
  }
  std::set<std::uint64_t> skip;
  for (int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--fork")
    {
      fork = true;
    }
    else if (a == "--report-only")
    {
      reportOnly = true;
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a.rfind("--time-limit=", 0) == 0)
    {
      limit = std::atoi(a.c_str() + 13);
    }
    else if (a.rfind("--skip=", 0) == 0)
    {
      const char* p = a.c_str() + 7;
      while (*p)
      {
        char* end;
        skip.insert(std::strtoull(p, &end, 10));
        p = *end ? end + 1 : end;
      }
    }
  }
  limit = std::max(1, limit);
  vtkNew<QuietOutput> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  fvfuzz::InstallCrashReport("FUZZ");

  std::map<int, int> counts;
  std::map<std::string, int> refusals;
  std::map<std::uint64_t, Result> failures;
  double slowest = 0.0, total = 0.0;
  std::uint64_t slowestSeed = first;
  const auto t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < cases; ++c)
  {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(c);
    if (skip.count(seed))
    {
      continue;
    }
    Result r;
    std::string desc;
    if (fork)
    {
      r = ForkCase(seed, verbose, limit, desc);
    }
    else
    {
      alarm(static_cast<unsigned>(limit));
      r = RunCase(seed, verbose);
      fvfuzz::MakeCase(seed, desc);
      alarm(0);
      if (r.What != INVALID && r.Seconds > limit)
      {
        r.What = SLOW;
        r.Text = std::to_string(r.Seconds) + " s";
      }
    }
    counts[r.What]++;
    total += r.Seconds;
    if (r.Seconds > slowest)
    {
      slowest = r.Seconds;
      slowestSeed = seed;
    }
    if (r.What == REFUSED)
    {
      refusals[Bucket(r.Text)]++;
    }
    else if (r.What >= INVALID)
    {
      std::printf("FUZZ FAILURE %s seed %llu: %s\n  input: %s\n", OutcomeName[r.What],
        static_cast<unsigned long long>(seed), r.Text.c_str(), desc.c_str());
      std::fflush(stdout);
      failures[seed] = r;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("filter fuzz: %d cases from seed %llu (%zu skipped), %.1f s (%.1f in cases)%s\n",
    cases, static_cast<unsigned long long>(first), skip.size(), wall, total,
    fork ? ", forked" : "");
  for (int k = BUILT; k <= SLOW; ++k)
  {
    std::printf("  %-15s %d\n", OutcomeName[k], counts[k]);
  }
  std::printf(
    "  slowest case: seed %llu, %.3f s\n", static_cast<unsigned long long>(slowestSeed), slowest);
  std::printf("  refusals by message:\n");
  std::vector<std::pair<int, std::string>> sorted;
  for (const auto& kv : refusals)
  {
    sorted.emplace_back(kv.second, kv.first);
  }
  std::sort(sorted.rbegin(), sorted.rend());
  for (const auto& kv : sorted)
  {
    std::printf("    %6d  %s\n", kv.first, kv.second.c_str());
  }
  if (!failures.empty())
  {
    std::printf("  failing seeds:");
    for (const auto& kv : failures)
    {
      std::printf(" %llu", static_cast<unsigned long long>(kv.first));
    }
    std::printf("\n");
  }
  FV_CHECK(counts[BUILT] >= (cases - static_cast<int>(skip.size())) / 10,
    "too few cases built (%d)", counts[BUILT]);
  if (!failures.empty() && !reportOnly)
  {
    std::printf("FAILED: %zu failing cases\n", failures.size());
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
