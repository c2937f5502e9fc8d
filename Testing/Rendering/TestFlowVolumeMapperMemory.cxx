// SPDX-License-Identifier: BSD-3-Clause
// Host memory and validation cost of vtkFlowVolumeMapper's upload.
//
//   FlowVolumesRenderingTests TestFlowVolumeMapperMemory [cubes per axis] [repeats] [mode]
//   [compressible]
//
// A block of cubes split into 6 tets each (Kuhn: conforming) is drawn once
// per repeat (the grid modified in between, so each render uploads). Printed:
// the peak resident memory the first upload adds (VmHWM, reset through
// /proc/self/clear_refs; on a software OpenGL it includes the driver's copies
// of the buffers), per tet; and, per repeat, the mapper's validation and
// preparation times (min/median/max and their ratio, printed). Asserted:
// something is drawn, every tet is uploaded, both times are measured.
// Default: 20 cubes per axis (48 k tets), 3 repeats, Exact.
#include "FlowVolumeRenderingTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
/// n^3 unit cubes (edge 1/n), 6 tets each, sharing the (n+1)^3 points.
vtkSmartPointer<vtkUnstructuredGrid> Block(int n)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const int m = n + 1;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(m) * m * m);
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        pts->SetPoint(
          (static_cast<vtkIdType>(k) * m + j) * m + i, double(i) / n, double(j) / n, double(k) / n);
      }
    }
  }
  grid->SetPoints(pts);
  grid->AllocateExact(6 * static_cast<vtkIdType>(n) * n * n, 4);
  // Kuhn's 6 tets of a cube along the diagonal 0-7 (corner bits x, y, z).
  static const int T[6][4] = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 },
    { 0, 4, 5, 7 }, { 0, 5, 1, 7 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        vtkIdType c[8];
        for (int b = 0; b < 8; ++b)
        {
          c[b] =
            (static_cast<vtkIdType>(k + ((b >> 2) & 1)) * m + j + ((b >> 1) & 1)) * m + i + (b & 1);
        }
        for (const auto& t : T)
        {
          const vtkIdType ids[4] = { c[t[0]], c[t[1]], c[t[2]], c[t[3]] };
          grid->InsertNextCell(VTK_TETRA, 4, ids);
        }
      }
    }
  }
  return grid;
}

/// A field of /proc/self/status in kB (VmHWM, VmRSS), -1 when unreadable.
long StatusKB(const char* key)
{
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(f, line))
  {
    if (line.compare(0, k.size(), k) == 0)
    {
      return std::atol(line.c_str() + k.size());
    }
  }
  return -1;
}

bool ResetPeak()
{
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  return static_cast<bool>(f);
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}

int TestFlowVolumeMapperMemory(int argc, char* argv[])
{
  const int n = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const int mode = argc > 3 ? std::atoi(argv[3]) : vtkFlowVolumeMapper::EXACT;
  auto grid = Block(n);
  const vtkIdType tets = grid->GetNumberOfCells();

  vtkNew<vtkFlowVolumeMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetCompositeMode(mode);
  mapper->SetCompressible(argc > 4 && std::atoi(argv[4]) != 0); // every face a jump face
  mapper->SetTau(2.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  ren->AddVolume(volume);
  vtkNew<vtkRenderWindow> rw;
  rw->SetMultiSamples(0);
  rw->SetSize(200, 200);
  rw->AddRenderer(ren);
  if (!vtkFlowVolumeMapper::IsSupported(rw))
  {
    std::printf("SKIP: the OpenGL context lacks what vtkFlowVolumeMapper needs\n");
    return 125;
  }
  ren->ResetCamera();

  const bool peakOk = ResetPeak();
  const long rss0 = StatusKB("VmRSS");
  rw->Render();
  const long hwm = StatusKB("VmHWM");
  if (peakOk && rss0 > 0 && hwm > 0)
  {
    std::printf("%lld tets, %lld points, mode %d: the first render's peak adds %.1f MB, %.0f bytes "
                "per tet\n",
      static_cast<long long>(tets), static_cast<long long>(grid->GetNumberOfPoints()), mode,
      (hwm - rss0) / 1024.0, 1024.0 * (hwm - rss0) / double(tets));
  }

  std::vector<double> val, prep, ratio;
  for (int r = 0; r < repeats; ++r)
  {
    if (r > 0)
    {
      grid->Modified();
      rw->Render();
    }
    val.push_back(mapper->GetLastValidationSeconds());
    prep.push_back(mapper->GetLastPreparationSeconds());
    ratio.push_back(val.back() / std::max(1e-12, prep.back()));
  }
  auto mm = [](const std::vector<double>& v, double& lo, double& hi)
  {
    lo = *std::min_element(v.begin(), v.end());
    hi = *std::max_element(v.begin(), v.end());
  };
  double vlo, vhi, plo, phi, rlo, rhi;
  mm(val, vlo, vhi);
  mm(prep, plo, phi);
  mm(ratio, rlo, rhi);
  std::printf("validation (s) min/median/max: %.4g %.4g %.4g\n", vlo, Median(val), vhi);
  std::printf(
    "preparation and upload (s) min/median/max: %.4g %.4g %.4g\n", plo, Median(prep), phi);
  std::printf("validation / preparation min/median/max: %.3f %.3f %.3f (%d repeats)\n", rlo,
    Median(ratio), rhi, repeats);

  int rc = EXIT_SUCCESS;
  auto px = fvrtest::Pixels(rw);
  long lit = 0;
  for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i)
  {
    lit += px->GetValue(i) != 0;
  }
  if (lit == 0 || mapper->GetNumberOfUploadedTets() != tets)
  {
    std::printf("FAILED: %ld lit values, %lld of %lld tets uploaded\n", lit,
      static_cast<long long>(mapper->GetNumberOfUploadedTets()), static_cast<long long>(tets));
    rc = EXIT_FAILURE;
  }
  // The ratio is a figure (printed above, in docs/rendering.md), not a
  // pass/fail: timings under a loaded CI machine are not deterministic.
  if (!(Median(val) >= 0.0) || !(Median(prep) > 0.0))
  {
    std::printf("FAILED: the validation and preparation times were not measured\n");
    rc = EXIT_FAILURE;
  }
  return rc;
}
