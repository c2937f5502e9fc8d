// SPDX-License-Identifier: BSD-3-Clause
// vtkFlowVolumeTetMesh, the mapper's CPU side, without a GL context: the
// validation counts and message, orientation (degenerate tets dropped), the
// face pairing (boundary faces; every face when tau varies per tet), the
// cell values, the host budget's limit and the host-memory estimate.
#include "vtkFlowVolumeMapper.h"
#include "vtkFlowVolumeTetMesh.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::printf("FAILED: %s\n", what.c_str());
    ++Failures;
  }
}

/// Two tets sharing a face, one degenerate tet, one with a point id out of
/// range and a triangle; a density scale per cell (2 for the second tet).
vtkSmartPointer<vtkUnstructuredGrid> Grid()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  const double x[6][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 },
    { 1, 1, 0 } };
  for (const auto& p : x)
  {
    pts->InsertNextPoint(p);
  }
  grid->SetPoints(pts);
  const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 3, 4 }, flat[4] = { 0, 1, 2, 5 },
                  bad[4] = { 0, 1, 2, 99 }, tri[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TETRA, 4, a);
  grid->InsertNextCell(VTK_TETRA, 4, b);
  grid->InsertNextCell(VTK_TETRA, 4, flat);
  grid->InsertNextCell(VTK_TETRA, 4, bad);
  grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
  vtkNew<vtkDoubleArray> density;
  density->SetName("DensityScale");
  for (double s : { 1.0, 2.0, 1.0, 1.0, 1.0 })
  {
    density->InsertNextValue(s);
  }
  grid->GetCellData()->AddArray(density);
  return grid;
}
}

int TestFlowVolumeTetMesh(int, char*[])
{
  auto grid = Grid();
  vtkDataArray* density = grid->GetCellData()->GetArray("DensityScale");

  // Exact mode with cell data: faces paired, tau varying per tet.
  {
    vtkFlowVolumeTetMesh mesh(grid, density, nullptr, 0);
    mesh.Validate();
    const auto& v = mesh.GetValidation();
    Check(v.NotTet == 1 && v.BadId == 1 && v.Invalid() == 2, "validation counts");
    const std::string msg = mesh.InvalidCellsMessage("DensityScale", "StepIndex");
    Check(msg ==
        "2 of 5 cells are not drawn: 1 not VTK_TETRA (only tetrahedra are drawn), 1 with a "
        "point id outside [0, 6).",
      "validation message: " + msg);
    Check(mesh.CenterPoints().empty(), "points within the float range");
    Check(mesh.GetShift()[0] == 0.5 && mesh.GetShift()[1] == 0.5 && mesh.GetShift()[2] == 0.5,
      "shift at the bounds' centre");
    Check(mesh.GetMaximumDensityScale() == 2.0, "the largest density scale");
    Check(mesh.Orient(true, true) == 1, "one degenerate tet dropped");
    Check(mesh.GetNumberOfTets() == 2, "two tets kept");
    std::vector<float> vertices, tets;
    Check(mesh.JumpFaces(true, vertices, tets) == 7, "every face: 7");
    Check(vertices.size() == 7 * 9 && tets.size() == 7 * 2, "jump face buffers");
    std::vector<float> values;
    mesh.CellValues(values);
    Check(values.size() == 4 && values[0] == 0.5f && values[2] == 1.0f && values[3] == 0.0f,
      "cell values: density over the largest, layer 0");
    Check(mesh.GetBudget().Peak > 0, "the budget counts the buffers");
  }
  // Uniform tau: only the 6 boundary faces.
  {
    vtkFlowVolumeTetMesh mesh(grid, nullptr, nullptr, 0);
    mesh.Validate();
    mesh.CenterPoints();
    mesh.Orient(true, false);
    std::vector<float> vertices, tets;
    Check(mesh.JumpFaces(false, vertices, tets) == 6, "boundary faces: 6");
  }
  // LinearAlpha / ExpTexture: vertex ids, face indices and unit-normal planes.
  {
    vtkFlowVolumeTetMesh mesh(grid, nullptr, nullptr, 0);
    mesh.Validate();
    mesh.CenterPoints();
    mesh.Orient(false, false);
    Check(mesh.GetTetVertices().size() == 8, "4 vertex ids per tet");
    std::vector<float> points;
    mesh.ShiftedPoints(points);
    Check(points.size() == 18 && points[0] == -0.5f, "points relative to the shift");
    std::vector<unsigned int> faces;
    mesh.FaceIndices(faces);
    Check(faces.size() == 24, "12 face indices per tet");
    std::vector<float> planes;
    mesh.FacePlanes(planes);
    Check(planes.size() == 32, "4 planes per tet");
  }
  // The budget's limit is a failed allocation.
  {
    vtkFlowVolumeTetMesh mesh(grid, nullptr, nullptr, 16);
    bool threw = false;
    try
    {
      mesh.Validate();
      mesh.Orient(true, false);
    }
    catch (const std::bad_alloc&)
    {
      threw = true;
    }
    Check(threw && mesh.GetBudget().Request > 16, "a request beyond the limit throws");
  }
  // The mapper's estimate is the mesh's.
  for (int mode : { vtkFlowVolumeMapper::LINEAR_ALPHA, vtkFlowVolumeMapper::EXP_TEXTURE,
         vtkFlowVolumeMapper::EXACT })
  {
    Check(vtkFlowVolumeMapper::EstimateHostBytes(1000, 5000, mode, true) ==
        vtkFlowVolumeTetMesh::EstimateHostBytes(1000, 5000, mode == vtkFlowVolumeMapper::EXACT,
          mode == vtkFlowVolumeMapper::EXP_TEXTURE, true),
      "estimate of mode " + std::to_string(mode));
  }
  std::printf("%d failures\n", Failures);
  return Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
