// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeFuzzInputs.h
 * @brief Random real VTK data objects and random vtkFlowVolumeFilter settings
 * for the filter and mapper fuzz harnesses: every case is a function of one
 * 64-bit seed, and comes with a one-line description of what it built.
 *
 * Fields: vtkImageData (random extents, spacing incl. 0 / negative / huge,
 * direction matrices incl. singular and NaN), vtkRectilinearGrid (coordinate
 * arrays non-monotonic, of integer type, shorter than the dimensions),
 * vtkStructuredGrid (warped, collapsed), vtkUnstructuredGrid (tetrahedralised
 * images; valid cells of every linear, quadratic, Lagrange, Bezier and
 * polyhedral type; garbage cells), vtkPolyData (polygons up to 200 sides,
 * polylines, strips, vertices), vtkAnalyticFlowSource (also moved by
 * vtkImageChangeInformation), vtkOverlappingAMR (REFINEDCELL blanking),
 * vtkMultiBlockDataSet and vtkPartitionedDataSetCollection (nested, empty
 * blocks). Vectors of every array type (AOS and SOA) and 1, 2, 3, 4 or 9
 * components, point or cell data, with NaN / Inf / huge / denormal values;
 * ghost arrays (HIDDENCELL, REFINEDCELL, DUPLICATE*, HIDDENPOINT).
 *
 * The pieces, by concept: FlowVolumeFuzzRandom.h (the generator, the field
 * function), FlowVolumeFuzzArrays.h (vector, decoy and ghost arrays),
 * FlowVolumeFuzzGrids.h (images, rectilinear and structured grids),
 * FlowVolumeFuzzCells.h (unstructured grids, polydata),
 * FlowVolumeFuzzFields.h (analytic, AMR, composites: the case's field) and
 * FlowVolumeFuzzSettings.h (the filter's settings, seed sources). The order
 * in which a case draws its numbers is fixed: a seed gives the same case.
 */
#ifndef FlowVolumeFuzzInputs_h
#define FlowVolumeFuzzInputs_h

#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeFuzzArrays.h"
#include "FlowVolumeFuzzCells.h"
#include "FlowVolumeFuzzFields.h"
#include "FlowVolumeFuzzGrids.h"
#include "FlowVolumeFuzzRandom.h"
#include "FlowVolumeFuzzSettings.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

namespace fvfuzz
{

/// One case: the field and the configured filter, from a seed.
inline vtkSmartPointer<vtkFlowVolumeFilter> MakeCase(std::uint64_t seed, std::string& desc)
{
  Rng r(seed);
  auto field = MakeField(r);
  auto fv = vtkSmartPointer<vtkFlowVolumeFilter>::New();
  fv->SetInputData(field);
  Configure(r, fv, field);
  desc = r.Desc;
  return fv;
}

} // namespace fvfuzz

#endif
