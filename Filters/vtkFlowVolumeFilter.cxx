// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFlowVolumeFilter.h"

#include "FlowVolumeBuilder.h"
#include "FlowVolumeCollectiveField.h"
#include "FlowVolumeAnalyticFlows.h"
#include "FlowVolumeDataSetField.h"
#include "FlowVolumeGeometry.h"
#include "FlowVolumeParallel.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStructuredGrid.h>
#include <vtkExplicitStructuredGrid.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFlowVolumeFilter);

namespace
{
namespace fv = flowvolumes;

static_assert(sizeof(vtkIdType) == sizeof(std::int64_t), "FlowVolumes needs 64-bit vtkIdType");

template <typename ArrayT, typename T>
vtkSmartPointer<ArrayT> Adopt(fv::Buffer<T>& buf, const char* name, int components)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  const vtkIdType n = static_cast<vtkIdType>(buf.size());
  T* p = buf.release();
  if (p)
  {
    a->SetArray(reinterpret_cast<typename ArrayT::ValueType*>(p), n, 0,
      ArrayT::VTK_DATA_ARRAY_FREE);
  }
  return a;
}

void AddCount(vtkFieldData* fd, const char* name, std::int64_t value)
{
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

/// Whether a polygon or strip of pd refers to a point outside [0, points):
/// the first such cell and id.
bool BadPointId(vtkPolyData* pd, vtkIdType points, vtkIdType& cell, vtkIdType& id)
{
  cell = 0;
  for (vtkCellArray* ca : { pd->GetPolys(), pd->GetStrips() })
  {
    auto it = vtk::TakeSmartPointer(ca->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        if (ids[k] < 0 || ids[k] >= points)
        {
          id = ids[k];
          return true;
        }
      }
    }
  }
  return false;
}

/// Triangles of the polygons and strips of a vtkPolyData; an error (and no
/// triangles) when a cell refers to a point the polydata does not have.
std::string Triangulate(vtkPolyData* pd, fv::SeedSurface& seed, std::int64_t& skipped)
{
  vtkPoints* pts = pd->GetPoints();
  const vtkIdType np = pts ? pts->GetNumberOfPoints() : 0;
  vtkIdType cell, bad;
  if (BadPointId(pd, np, cell, bad))
  {
    return "The seed source's cell " + std::to_string(cell) + " refers to point " +
      std::to_string(bad) + ", but it has " + std::to_string(np) + " points.";
  }
  seed.Points.resize(static_cast<std::size_t>(3 * np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->GetPoint(i, &seed.Points[3 * i]);
  }
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> tris;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++skipped;
      continue;
    }
    if (n == 3)
    {
      seed.Triangles.insert(seed.Triangles.end(), ids, ids + 3);
      continue;
    }
    polygon->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), pts);
    tris->Reset();
    if (polygon->Triangulate(tris) && tris->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType k = 0; k < tris->GetNumberOfIds(); ++k)
      {
        seed.Triangles.push_back(ids[tris->GetId(k)]);
      }
    }
    else
    {
      // Not a simple planar polygon: a fan keeps every point.
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[0], ids[k], ids[k + 1] });
      }
    }
  }
  auto st = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (st->GoToFirstCell(); !st->IsDoneWithTraversal(); st->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    st->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      if (k % 2 == 0)
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k], ids[k + 1], ids[k + 2] });
      }
      else
      {
        seed.Triangles.insert(seed.Triangles.end(), { ids[k + 1], ids[k], ids[k + 2] });
      }
    }
  }
  return std::string();
}

} // namespace

//------------------------------------------------------------------------------
struct vtkFlowVolumeFilter::FieldCache
{
  std::unique_ptr<fv::Field> Field;
  fv::DataSetFieldInfo Info;
  vtkDataObject* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkMTimeType FilterTime = 0; // the array selection lives in the filter's MTime
  bool Analytic = false;
  int WarnedTimes = 0;
  vtkDataObject* WarnedInput = nullptr;
  /// Blanked cells whose vectors are used (HIDDENCELL where blanked cells
  /// are not skipped) and blanked points: counted once per field.
  vtkIdType HiddenCells = 0;
  vtkIdType HiddenPoints = 0;
};

namespace
{
/// The closed form carried by vtkAnalyticFlowSource's output (field-data
/// arrays "AnalyticFlow" and "AnalyticFlowGeometry"), defined inside the
/// image's bounds; nullptr (and why) when the input does not carry one or
/// was moved since it was sampled.
std::unique_ptr<fv::Field> MakeAnalyticField(
  vtkDataObject* input, fv::DataSetFieldInfo& info, std::string& error)
{
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  std::array<double, fv::flows::NumberOfParameters> params;
  if (!fv::ReadAnalyticMarker(image, params.data(), error))
  {
    return nullptr;
  }
  info = fv::DataSetFieldInfo();
  info.Blocks = 1;
  info.Vectors = 1;
  info.ArrayName = "AnalyticFlow";
  return std::make_unique<fv::FunctionField>(
    [params](const double x[3], double v[3]) { fv::flows::Evaluate(params.data(), x, v); },
    image->GetBounds());
}

/// Calls f on every dataset of input (a dataset or the leaves of a composite).
template <typename F>
void ForEachDataSet(vtkDataObject* input, F&& f)
{
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        f(ds);
      }
    }
    return;
  }
  if (auto* ds = vtkDataSet::SafeDownCast(input))
  {
    f(ds);
  }
}

/// Whether input has a dataset with points and cells: something to sample.
/// (A piece with points but no cells is no piece of the field.)
bool HasCells(vtkDataObject* input)
{
  bool any = false;
  ForEachDataSet(input, [&any](vtkDataSet* ds) {
    any = any || (ds->GetNumberOfPoints() > 0 && ds->GetNumberOfCells() > 0);
  });
  return any;
}

/// Cells (or points) of input's datasets whose ghost array has flag set.
vtkIdType CountGhosts(vtkDataObject* input, bool cells, unsigned char flag)
{
  vtkIdType n = 0;
  ForEachDataSet(input, [&](vtkDataSet* ds) {
    vtkUnsignedCharArray* ghost = cells ? ds->GetCellGhostArray() : ds->GetPointGhostArray();
    for (vtkIdType i = 0; ghost && i < ghost->GetNumberOfValues(); ++i)
    {
      n += (ghost->GetValue(i) & flag) != 0;
    }
  });
  return n;
}

/// The seed used, as polydata: its triangles with three finite, distinct
/// points (those the builder can use) and the points they use.
void WriteSeed(const fv::SeedSurface& seed, vtkPolyData* seedOutput)
{
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  auto usable = [&](std::int64_t id) {
    return id >= 0 && id < np && std::isfinite(seed.Points[3 * id]) &&
      std::isfinite(seed.Points[3 * id + 1]) && std::isfinite(seed.Points[3 * id + 2]);
  };
  auto keep = [&](const std::int64_t* ids) {
    return usable(ids[0]) && usable(ids[1]) && usable(ids[2]) && ids[0] != ids[1] &&
      ids[1] != ids[2] && ids[2] != ids[0];
  };
  // The points of the kept triangles, in their order.
  std::vector<vtkIdType> map(static_cast<std::size_t>(np), -1);
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    if (keep(&seed.Triangles[t]))
    {
      map[seed.Triangles[t]] = map[seed.Triangles[t + 1]] = map[seed.Triangles[t + 2]] = 0;
    }
  }
  vtkNew<vtkPoints> sp;
  sp->SetDataTypeToDouble();
  for (std::int64_t i = 0; i < np; ++i)
  {
    if (map[i] == 0)
    {
      map[i] = sp->InsertNextPoint(&seed.Points[3 * i]);
    }
  }
  vtkNew<vtkCellArray> tris;
  for (std::size_t t = 0; t + 2 < seed.Triangles.size(); t += 3)
  {
    const std::int64_t* ids = &seed.Triangles[t];
    if (keep(ids))
    {
      const vtkIdType tri[3] = { map[ids[0]], map[ids[1]], map[ids[2]] };
      tris->InsertNextCell(3, tri);
    }
  }
  seedOutput->SetPoints(sp);
  seedOutput->SetPolys(tris);
}

/// " (the filter was asked for ...)": the array the filter was told to
/// process, for the message that none was found.
std::string RequestedArray(vtkInformation* info)
{
  if (!info || !info->Has(vtkDataObject::FIELD_NAME()))
  {
    return " (no array was named and the input has no active vectors)";
  }
  const int association = info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : -1;
  const char* where = association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "point "
    : association == vtkDataObject::FIELD_ASSOCIATION_CELLS                 ? "cell "
    : association == vtkDataObject::FIELD_ASSOCIATION_NONE                  ? "field-data "
                                                                            : "";
  return std::string(" (the filter was asked for the ") + where + "array '" +
    info->Get(vtkDataObject::FIELD_NAME()) + "')";
}

/// The points the seed's triangles use (valid ids, counted once).
std::int64_t UsedPoints(const fv::SeedSurface& seed)
{
  const std::int64_t np = static_cast<std::int64_t>(seed.Points.size() / 3);
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  std::int64_t n = 0;
  for (std::int64_t id : seed.Triangles)
  {
    if (id >= 0 && id < np && !used[id])
    {
      used[id] = 1;
      ++n;
    }
  }
  return n;
}

/// Offsets 0, 4, 8, ... of n tets.
template <typename ArrayT>
vtkSmartPointer<ArrayT> TetOffsets(vtkIdType nTets)
{
  auto offsets = vtkSmartPointer<ArrayT>::New();
  offsets->SetNumberOfValues(nTets + 1);
  auto* o = offsets->GetPointer(0);
  using T = typename ArrayT::ValueType;
  vtkSMPTools::For(0, nTets + 1, [o](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      o[i] = static_cast<T>(4 * i);
    }
  });
  return offsets;
}

/// Hand the builder's buffers to VTK arrays of output (no copies).
void WriteFlowVolume(fv::BuilderOutput& out, const fv::BuilderOptions& opt, vtkUnstructuredGrid* output)
{
  const vtkIdType nTets = out.GetNumberOfTets();
  vtkNew<vtkPoints> points;
  points->SetData(Adopt<vtkDoubleArray>(out.Points, "Points", 3));
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(Adopt<vtkDoubleArray>(out.PointTime, "Time", 1));
  pd->AddArray(Adopt<vtkIntArray>(out.PointStep, "StepIndex", 1));
  pd->AddArray(Adopt<vtkUnsignedCharArray>(out.PointState, "VertexState", 1));
  if (opt.ComputeSeedPoints)
  {
    pd->AddArray(Adopt<vtkDoubleArray>(out.SeedPoints, "SeedPoint", 3));
  }
  pd->SetActiveScalars("Time");
  // 32-bit connectivity when the points fit (the usual case): 20 bytes less
  // per tet, and what OpenGL index buffers take.
  vtkNew<vtkCellArray> cells;
  if (opt.Use32BitIds)
  {
    cells->SetData(TetOffsets<vtkTypeInt32Array>(nTets),
      Adopt<vtkTypeInt32Array>(out.Connectivity32, "", 1));
  }
  else
  {
    cells->SetData(
      TetOffsets<vtkIdTypeArray>(nTets), Adopt<vtkIdTypeArray>(out.Connectivity, "", 1));
  }
  output->SetCells(VTK_TETRA, cells);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(Adopt<vtkIntArray>(out.CellStep, "StepIndex", 1));
  if (opt.ComputeVolume)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.Volume, "Volume", 1));
  }
  if (opt.ComputeDensity)
  {
    cd->AddArray(Adopt<vtkDoubleArray>(out.Density, "DensityScale", 1));
    cd->SetActiveScalars("DensityScale");
  }
}

/// Keep the tets [first, last) of out, and the points they use (in their
/// order): this rank's share of a flow volume built on every rank.
void KeepTets(fv::BuilderOutput& out, std::int64_t first, std::int64_t last, bool use32)
{
  const std::int64_t np = out.GetNumberOfPoints();
  const std::int64_t nt = out.GetNumberOfTets();
  first = std::max<std::int64_t>(0, std::min(first, nt));
  last = std::max(first, std::min(last, nt));
  auto conn = [&](std::int64_t i) -> std::int64_t {
    return use32 ? out.Connectivity32[i] : out.Connectivity[i];
  };
  std::vector<std::int64_t> map(np, -1);
  for (std::int64_t i = 4 * first; i < 4 * last; ++i)
  {
    map[conn(i)] = 0;
  }
  std::int64_t kept = 0;
  for (std::int64_t p = 0; p < np; ++p)
  {
    if (map[p] == 0)
    {
      map[p] = kept;
      for (int k = 0; k < 3; ++k)
      {
        out.Points[3 * kept + k] = out.Points[3 * p + k];
      }
      out.PointTime[kept] = out.PointTime[p];
      out.PointStep[kept] = out.PointStep[p];
      out.PointState[kept] = out.PointState[p];
      if (out.SeedPoints.size() > 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          out.SeedPoints[3 * kept + k] = out.SeedPoints[3 * p + k];
        }
      }
      ++kept;
    }
  }
  out.Points.truncate(3 * kept);
  out.PointTime.truncate(kept);
  out.PointStep.truncate(kept);
  out.PointState.truncate(kept);
  out.SeedPoints.truncate(out.SeedPoints.size() > 0 ? 3 * kept : 0);
  for (std::int64_t t = first; t < last; ++t)
  {
    const std::int64_t d = t - first;
    for (int k = 0; k < 4; ++k)
    {
      if (use32)
      {
        out.Connectivity32[4 * d + k] = static_cast<std::int32_t>(map[out.Connectivity32[4 * t + k]]);
      }
      else
      {
        out.Connectivity[4 * d + k] = map[out.Connectivity[4 * t + k]];
      }
    }
    out.CellStep[d] = out.CellStep[t];
    if (out.Volume.size() > 0)
    {
      out.Volume[d] = out.Volume[t];
    }
    if (out.Density.size() > 0)
    {
      out.Density[d] = out.Density[t];
    }
  }
  const std::size_t n = static_cast<std::size_t>(last - first);
  out.Connectivity32.truncate(use32 ? 4 * n : 0);
  out.Connectivity.truncate(use32 ? 0 : 4 * n);
  out.CellStep.truncate(n);
  out.Volume.truncate(out.Volume.size() > 0 ? n : 0);
  out.Density.truncate(out.Density.size() > 0 ? n : 0);
}
}

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::~vtkFlowVolumeFilter() = default;

//------------------------------------------------------------------------------
vtkFlowVolumeFilter::vtkFlowVolumeFilter()
  : Cache(new FieldCache)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS,
    vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceConnection(vtkAlgorithmOutput* algOutput)
{
  this->SetInputConnection(1, algOutput);
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetSourceData(vtkPolyData* source)
{
  this->SetInputData(1, source);
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The field: the piece asked of the output (the executive's default copy,
  // distributed in parallel).
  // The seed: whole, on every rank (every rank builds the whole front).
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* seedInfo = inputVector[1]->GetInformationObject(0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    seedInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

//------------------------------------------------------------------------------
/// What one execution carries from step to step.
struct vtkFlowVolumeFilter::RunContext
{
  vtkMultiProcessController* Controller = nullptr;
  bool Parallel = false;   ///< more than one rank
  bool Collective = false; ///< several ranks hold pieces: sampled collectively
  bool Idle = false;       ///< another rank holds the whole field and works alone
  int Rank = 0;            ///< in a collective run; 0 else
  int Ranks = 1;
  bool Speak = true;       ///< warnings about the whole run: once (rank 0)
  std::string Phase;       ///< what is being done (for an out-of-memory error)
  fv::SeedSurface Seed;
  std::int64_t SkippedCells = 0;
  double NormalUsed[3] = { 0, 0, 0 };
  fv::Field* Field = nullptr;
  std::unique_ptr<fv::ControllerCommunicator> Communicator; // outlives CollectiveField
  std::unique_ptr<fv::CollectiveField> CollectiveField;
  fv::DataSetFieldInfo Info;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  double Diagonal = 0.0;

  /// In a collective run, the first rank's error on every rank (the ranks
  /// must not part before a collective step); else error as it is.
  std::string Agree(const std::string& error) const
  {
    return this->Collective ? fv::AgreeOnError(this->Controller, error) : error;
  }
};

//------------------------------------------------------------------------------
int vtkFlowVolumeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* seedOutput = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  if (seedOutput)
  {
    seedOutput->Initialize();
  }
  RunContext ctx;
  ctx.Controller = vtkMultiProcessController::GetGlobalController();
  ctx.Parallel = fv::IsParallel(ctx.Controller);

  // 1. Local checks: the parameters, this rank's piece of the field, the
  // seed source. 2. Agreed on by every rank before any goes on.
  std::string error = this->CheckParameters();
  bool hasPiece = false;
  if (error.empty())
  {
    error = input ? this->PrepareField(input, hasPiece) : "no input field";
  }
  if (error.empty() && this->SeedType == SOURCE)
  {
    error = this->ReadSeedSource(inputVector[1], ctx);
  }
  error = fv::AgreeOnError(ctx.Controller, error);
  // 3. Which ranks work; the whole seed everywhere.
  if (error.empty())
  {
    error = this->DecideRanks(hasPiece, ctx);
  }
  // 4. The flow volume (on the rank that holds the field alone, or on all).
  if (error.empty() && !ctx.Idle)
  {
    error = this->Execute(inputVector, ctx, output, seedOutput);
  }
  // 5. Every rank returns the same answer.
  if (ctx.Parallel)
  {
    error = fv::AgreeOnError(ctx.Controller, error);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    if (seedOutput)
    {
      seedOutput->Initialize();
    }
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::CheckParameters() const
{
  std::ostringstream e;
  auto finite = [&e](const char* name, double v, double low, bool lowOpen) {
    if (!std::isfinite(v) || v < low || (lowOpen && v == low))
    {
      e << name << " must be finite and " << (lowOpen ? "above " : "at least ") << low
        << " (it is " << v << ")";
      return false;
    }
    return true;
  };
  fv::BuilderOptions steps;
  steps.TimeStep = this->TimeStep;
  steps.NumberOfSteps = this->NumberOfSteps;
  const std::string stepsError = fv::CheckBuilderOptions(steps);
  if (!stepsError.empty())
  {
    return stepsError;
  }
  if (!finite("AbsoluteTolerance", this->AbsoluteTolerance, 0.0, false) ||
    !finite("RelativeTolerance", this->RelativeTolerance, 0.0, false) ||
    !finite("MinimumStepSize", this->MinimumStepSize, 0.0, false) ||
    !finite("MaximumStepSize", this->MaximumStepSize, 0.0, false) ||
    !finite("MaximumAngle", this->MaximumAngle, 0.0, false))
  {
    return e.str();
  }
  if (this->MaximumAngle > 180.0)
  {
    return "MaximumAngle must be at most 180 degrees (it is " + std::to_string(this->MaximumAngle) +
      ")";
  }
  struct Count
  {
    const char* Name;
    long long Value, Least;
  };
  const Count counts[] = { { "NumberOfSubSteps", this->NumberOfSubSteps, 1 },
    { "MaximumNumberOfSubSteps", this->MaximumNumberOfSubSteps, 1 },
    { "MaximumNumberOfVertices", this->MaximumNumberOfVertices, 3 } };
  for (const Count& c : counts)
  {
    if (c.Value < c.Least)
    {
      return std::string(c.Name) + " must be at least " + std::to_string(c.Least) + " (it is " +
        std::to_string(c.Value) + ")";
    }
  }
  if (this->NumberOfThreads < 0)
  {
    return "NumberOfThreads must be 0 (all cores) or more (it is " +
      std::to_string(this->NumberOfThreads) + ")";
  }
  if (std::isnan(this->MaximumEdgeLength))
  {
    return "MaximumEdgeLength is NaN (0: the seed's longest edge; < 0: no length criterion)";
  }
  if (this->SeedType == POLYGON)
  {
    if (!finite("SeedRadius", this->SeedRadius, 0.0, true))
    {
      return e.str();
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(this->SeedCenter[k]) || !std::isfinite(this->SeedNormal[k]))
      {
        return std::string(std::isfinite(this->SeedCenter[k]) ? "SeedNormal" : "SeedCenter") +
          " is not finite";
      }
    }
    if (this->NumberOfSides < 3)
    {
      return "NumberOfSides must be at least 3 (it is " + std::to_string(this->NumberOfSides) +
        ")";
    }
    if (this->NumberOfSides > this->MaximumNumberOfVertices - 1)
    {
      return "NumberOfSides (" + std::to_string(this->NumberOfSides) +
        ") exceeds MaximumNumberOfVertices - 1 (" +
        std::to_string(this->MaximumNumberOfVertices - 1) + ")";
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::PrepareField(vtkDataObject* input, bool& hasPiece)
{
  FieldCache& cache = *this->Cache;
  hasPiece = HasCells(input);
  if (!hasPiece)
  {
    cache.Field.reset(); // nothing to sample here (another rank may hold the field)
    cache.Info = fv::DataSetFieldInfo();
    cache.Input = nullptr;
    cache.HiddenCells = cache.HiddenPoints = 0;
    return std::string();
  }
  const vtkMTimeType inputTime = input->GetMTime();
  if (cache.Field && cache.Input == input && cache.InputTime == inputTime &&
    cache.FilterTime == this->GetInputArrayInformation(0)->GetMTime() &&
    cache.Analytic == (this->UseAnalyticField != 0))
  {
    return std::string(); // the field is reused while nothing changed
  }
  std::string error;
  cache.Field.reset();
  cache.Input = nullptr;
  try
  {
    auto select = [this](vtkDataSet* ds, int& association) {
      return this->GetInputArrayToProcess(0, ds, association);
    };
    cache.Analytic = this->UseAnalyticField != 0;
    cache.Field = cache.Analytic ? MakeAnalyticField(input, cache.Info, error)
                                 : fv::MakeDataSetField(input, select, cache.Info, error);
  }
  catch (const std::exception& x)
  {
    cache.Field.reset();
    error = std::string("out of memory (") + x.what() + ")";
  }
  if (!cache.Field)
  {
    if (error == "no vector array to process")
    {
      error += RequestedArray(this->GetInputArrayInformation(0));
    }
    return "Cannot use the input as a vector field: " + (error.empty() ? "it is empty" : error) +
      ".";
  }
  cache.Input = input;
  cache.InputTime = inputTime;
  cache.FilterTime = this->GetInputArrayInformation(0)->GetMTime();
  // Blanked cells and points (warned at each run, counted once here). In a
  // composite (AMR above all) a blanked cell does not answer where another
  // block holds the point, and structured and explicit structured grids make
  // their blanked cells empty (a point there is outside the field): those
  // are not counted. Elsewhere blanked cells' vectors are used as they are.
  const bool skipsBlanked = vtkCompositeDataSet::SafeDownCast(input) ||
    vtkStructuredGrid::SafeDownCast(input) || vtkExplicitStructuredGrid::SafeDownCast(input);
  cache.HiddenCells = skipsBlanked ? 0 : CountGhosts(input, true, vtkDataSetAttributes::HIDDENCELL);
  cache.HiddenPoints = CountGhosts(input, false, vtkDataSetAttributes::HIDDENPOINT);
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::ReadSeedSource(vtkInformationVector* seedInput, RunContext& ctx)
{
  vtkPolyData* source = vtkPolyData::GetData(seedInput, 0);
  if (!source)
  {
    return "SeedType is SOURCE but no seed polydata is connected to input 1.";
  }
  try
  {
    return Triangulate(source, ctx.Seed, ctx.SkippedCells);
  }
  catch (const std::exception& x)
  {
    ctx.Seed = fv::SeedSurface();
    return std::string("Out of memory reading the seed source (") + x.what() + ").";
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::DecideRanks(bool hasPiece, RunContext& ctx)
{
  // How many ranks hold a piece of the field. One: it works alone, the
  // others output nothing. Several: the field is sampled collectively (every
  // rank builds the same front, each samples inside its own piece) and every
  // rank takes part, with or without a piece.
  const int holders = fv::CountRanks(ctx.Controller, hasPiece);
  if (holders == 0)
  {
    return ctx.Parallel ? "Cannot use the input as a vector field: no rank holds a point and a "
                          "cell of it."
                        : "Cannot use the input as a vector field: the field is empty (no "
                          "dataset with points and cells).";
  }
  if (this->SeedType == SOURCE)
  {
    // Every rank builds the whole front: a seed whose pieces differ between
    // the ranks (distributed upstream, or on some ranks only) is gathered.
    try
    {
      fv::MakeSeedWhole(ctx.Controller, ctx.Seed);
    }
    catch (const std::exception& x)
    {
      return std::string("Out of memory gathering the seed (") + x.what() + ").";
    }
    if (ctx.Seed.Triangles.empty())
    {
      return "The seed source has no polygons.";
    }
    const std::int64_t used = UsedPoints(ctx.Seed);
    if (used > this->MaximumNumberOfVertices)
    {
      return "The seed source has " + std::to_string(used) +
        " points in its polygons, more than MaximumNumberOfVertices (" +
        std::to_string(this->MaximumNumberOfVertices) +
        ", the cap on the vertices of every surface): use a coarser seed or raise the cap.";
    }
  }
  ctx.Collective = holders > 1;
  ctx.Idle = ctx.Parallel && holders == 1 && !hasPiece;
  ctx.Rank = ctx.Collective ? ctx.Controller->GetLocalProcessId() : 0;
  ctx.Ranks = ctx.Collective ? ctx.Controller->GetNumberOfProcesses() : 1;
  ctx.Speak = ctx.Rank == 0;
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::Execute(vtkInformationVector** inputVector, RunContext& ctx,
  vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  try
  {
    ctx.Phase = "preparing the field";
    std::string error = this->SetUpField(inputVector, ctx);
    if (error.empty() && this->SeedType == POLYGON)
    {
      ctx.Phase = "building the seed";
      error = this->MakeDiskSeed(ctx);
    }
    error = ctx.Agree(error);
    if (!error.empty())
    {
      return error;
    }
    ctx.Phase = "building the flow volume";
    return this->BuildAndWrite(ctx, output, seedOutput);
  }
  catch (const std::bad_alloc&)
  {
    return "Out of memory while " + ctx.Phase + ".";
  }
  catch (const std::exception& x)
  {
    return "Cannot build the flow volume while " + ctx.Phase + ": " + x.what() + ".";
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::SetUpField(vtkInformationVector** inputVector, RunContext& ctx)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  FieldCache& cache = *this->Cache;
  ctx.Info = cache.Info;
  ctx.Field = cache.Field.get();
  vtkMultiProcessController* ctrl = ctx.Controller;
  if (ctx.Collective)
  {
    // Counts and bounds of the whole field, and the field that samples it
    // across the ranks.
    double counts[4] = { static_cast<double>(ctx.Info.Vectors),
      static_cast<double>(ctx.Info.NonFiniteVectors), static_cast<double>(ctx.Info.FlatBlocks),
      static_cast<double>(ctx.Info.DisagreeingBlockPairs) };
    double all[4] = { 0, 0, 0, 0 };
    ctrl->AllReduce(counts, all, 4, vtkCommunicator::SUM_OP);
    ctx.Info.Vectors = static_cast<vtkIdType>(all[0]);
    ctx.Info.NonFiniteVectors = static_cast<vtkIdType>(all[1]);
    ctx.Info.FlatBlocks = static_cast<long long>(all[2]);
    ctx.Info.DisagreeingBlockPairs = static_cast<long long>(all[3]);
    // A rank without a piece adds an empty box.
    double b[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    if (ctx.Field)
    {
      ctx.Field->GetBounds(b);
    }
    double lo[6], hi[6];
    fv::AllMinMax(ctrl, b, 6, lo, hi); // the least minimum, the largest maximum
    const double gb[6] = { lo[0], hi[1], lo[2], hi[3], lo[4], hi[5] };
    ctx.Communicator = std::make_unique<fv::ControllerCommunicator>(ctrl);
    ctx.CollectiveField = std::make_unique<fv::CollectiveField>(ctx.Field, *ctx.Communicator, gb);
    ctx.Field = ctx.CollectiveField.get();
  }
  if (ctx.Info.NonFiniteVectors == ctx.Info.Vectors)
  {
    return "Every vector of '" + ctx.Info.ArrayName + "' is NaN or infinite.";
  }
  if (ctx.Info.NonFiniteVectors > 0 && ctx.Speak)
  {
    vtkWarningMacro(<< ctx.Info.NonFiniteVectors << " of " << ctx.Info.Vectors << " vectors of '"
                    << ctx.Info.ArrayName
                    << "' are NaN or infinite; vertices that reach them stop there.");
  }
  this->WarnAboutInput(inputVector[0], input, ctx);
  ctx.Field->GetBounds(ctx.Bounds);
  const double* b = ctx.Bounds;
  ctx.Diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  return std::string();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::WarnAboutInput(
  vtkInformationVector* inputInfo, vtkDataObject* input, RunContext& ctx)
{
  FieldCache& cache = *this->Cache;
  // A time-varying input: the field at the requested time is taken as
  // steady (said once per input and number of time steps).
  vtkInformation* inInfo = inputInfo->GetInformationObject(0);
  const int nTimes = inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
    ? inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS())
    : 0;
  if (nTimes > 1 && ctx.Speak && (cache.WarnedTimes != nTimes || cache.WarnedInput != input))
  {
    const double t = input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
      ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
      : 0.0;
    vtkWarningMacro("The input has " << nTimes << " time steps: the field at time " << t
                                     << " is taken as steady (flow volumes follow a steady "
                                        "field; unsteady advection is not supported).");
    cache.WarnedTimes = nTimes;
    cache.WarnedInput = input;
  }
  // Blocks of a composite: skipped (no thickness) or overlapping with
  // different vectors.
  const fv::DataSetFieldInfo& info = ctx.Info;
  if (info.FlatBlocks > 0 && ctx.Speak)
  {
    vtkWarningMacro(<< info.FlatBlocks << " blocks of the input have no thickness and are not "
                                          "used as a field"
                    << (info.FlatReason.empty() ? std::string() : " (" + info.FlatReason + ")")
                    << ".");
  }
  if (info.DisagreeingBlockPairs > 0 && ctx.Speak)
  {
    vtkWarningMacro(<< info.DisagreeingBlockPairs
                    << " pairs of overlapping blocks of the input have different vectors where "
                       "they overlap; there a point is answered by the first block in order.");
  }
  const vtkIdType hiddenCells = cache.HiddenCells;
  if (hiddenCells > 0)
  {
    vtkWarningMacro(<< hiddenCells << " cells of the input are blanked (vtkGhostType HIDDENCELL); "
                             "the flow volume does not skip them: their vectors are interpolated "
                             "like any other. Remove them first (for example with Extract Ghost "
                             "Cells / Threshold) if their vectors are not valid.");
  }
  if (const vtkIdType hidden = cache.HiddenPoints)
  {
    vtkWarningMacro(<< hidden << " points of the input are blanked (vtkGhostType HIDDENPOINT); "
                             "the flow volume does not skip them: their vectors are interpolated "
                             "like any other. Remove the cells that use them first if their "
                             "vectors are not valid.");
  }
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::MakeDiskSeed(RunContext& ctx)
{
  fv::DiskSeedOptions options;
  for (int k = 0; k < 3; ++k)
  {
    options.Center[k] = this->ClampSeedToBounds
      ? std::min(std::max(this->SeedCenter[k], ctx.Bounds[2 * k]), ctx.Bounds[2 * k + 1])
      : this->SeedCenter[k];
    options.Normal[k] = this->SeedNormal[k];
  }
  options.Radius = this->SeedRadius;
  options.NumberOfSides = this->NumberOfSides;
  options.AlignWithFlow = this->AlignSeedWithFlow != 0;
  options.MaximumNumberOfVertices = this->MaximumNumberOfVertices;
  fv::DiskSeed disk;
  const std::string error = fv::MakeDiskSeed(*ctx.Field, options, disk);
  for (const std::string& warning : disk.Warnings)
  {
    if (ctx.Speak)
    {
      vtkWarningMacro(<< warning);
    }
  }
  ctx.Seed = std::move(disk.Surface);
  std::copy(disk.Normal, disk.Normal + 3, ctx.NormalUsed);
  return error;
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::SetUpOptions(const RunContext& ctx, fv::BuilderOptions& opt)
{
  opt.TimeStep = this->TimeStep;
  opt.NumberOfSteps = this->NumberOfSteps;
  fv::IntegratorOptions& io = opt.Integrator;
  io.Method = this->Integrator == RUNGE_KUTTA_4 ? fv::IntegratorOptions::RK4
                                                : fv::IntegratorOptions::DOPRI5;
  io.SubSteps = this->NumberOfSubSteps;
  const double scale = ctx.Diagonal > 0.0 && std::isfinite(ctx.Diagonal) ? ctx.Diagonal : 1.0;
  io.AbsoluteTolerance = this->AbsoluteTolerance * scale;
  io.RelativeTolerance = this->RelativeTolerance;
  if (!(io.AbsoluteTolerance > 0.0) && !(io.RelativeTolerance > 0.0))
  {
    io.AbsoluteTolerance = 1e-15 * scale; // both zero: as tight as doubles allow
  }
  io.LengthScale = scale;
  // A seed tiny against the field: the DOPRI5 tolerances (scaled by the
  // field) are then near the size of the seed, and its flow volume would be
  // integration noise (inverted tets): say so.
  const double seedEdge = fv::LongestEdge(ctx.Seed);
  const double atSeed = io.AbsoluteTolerance + io.RelativeTolerance * 0.5 * scale;
  if (this->Integrator != RUNGE_KUTTA_4 && seedEdge > 0.0 && atSeed > 0.01 * seedEdge &&
    ctx.Speak)
  {
    vtkWarningMacro("The seed (edge " << seedEdge << ") is tiny against the field (diagonal "
                                       << scale << "): the DOPRI5 tolerance there (" << atSeed
                                       << ") is over 1% of the seed's edge, so the flow volume "
                                          "may be integration noise (inverted tetrahedra). "
                                          "Lower AbsoluteTolerance and RelativeTolerance, use "
                                          "RK4 (its errors are alike for neighbouring vertices), "
                                          "or use a larger seed.");
  }
  for (int k = 0; k < 3; ++k)
  {
    io.Center[k] = 0.5 * (ctx.Bounds[2 * k] + ctx.Bounds[2 * k + 1]);
  }
  io.MinimumStep = this->MinimumStepSize;
  io.MaximumStep = this->MaximumStepSize;
  io.MaximumSubStepsPerLayer = this->MaximumNumberOfSubSteps;
  fv::RefinementOptions& ro = opt.Refinement;
  ro.Enabled = this->Refinement != 0;
  ro.MaximumEdgeLength = this->MaximumEdgeLength > 0.0
    ? this->MaximumEdgeLength
    : (this->MaximumEdgeLength == 0.0 ? fv::LongestEdge(ctx.Seed) : 0.0);
  ro.MaximumAngle = this->MaximumAngle;
  ro.Midpoints = this->MidpointMethod == READVECT ? fv::RefinementOptions::Readvect
                                                  : fv::RefinementOptions::Estimate;
  ro.MaximumNumberOfVertices = this->MaximumNumberOfVertices;
  opt.ComputeDensity = this->ComputeDensityScale != 0;
  opt.ComputeVolume = this->ComputeVolume != 0;
  opt.ComputeSeedPoints = this->ComputeSeedPoints != 0;
  // Points: the seed's, then at most the vertex cap per surface; 32-bit
  // offsets also need 4 x tets below 2^31 (6 tets per point at most, roughly).
  const double nv0 = static_cast<double>(ctx.Seed.Points.size() / 3);
  const double cap =
    ro.Enabled ? std::max(nv0, static_cast<double>(ro.MaximumNumberOfVertices)) : nv0;
  const double points = nv0 + 4.0 * nv0 + cap * (opt.NumberOfSteps + 1.0);
  opt.Use32BitIds = 4.0 * 8.0 * points < 2147483647.0;
}

//------------------------------------------------------------------------------
std::string vtkFlowVolumeFilter::BuildAndWrite(
  RunContext& ctx, vtkUnstructuredGrid* output, vtkPolyData* seedOutput)
{
  fv::BuilderOptions opt;
  this->SetUpOptions(ctx, opt);

  // Run, threaded as configured; progress and abort (together on every
  // rank of a collective run) several times per layer.
  fv::BuilderOutput out;
  std::string message;
  fv::Builder::Result result = fv::Builder::Failure;
  vtkMultiProcessController* ctrl = ctx.Controller;
  const bool collective = ctx.Collective;
  auto progress = [&](double f) {
    this->UpdateProgress(f);
    int abort = this->CheckAbort() ? 1 : 0;
    if (collective)
    {
      int any = 0; // every rank stops together
      ctrl->AllReduce(&abort, &any, 1, vtkCommunicator::MAX_OP);
      abort = any;
    }
    return abort == 0;
  };
  auto run = [&]() { result = fv::Builder::Run(*ctx.Field, ctx.Seed, opt, out, message, progress); };
  std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "Sequential";
  if (this->NumberOfThreads == 1)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, backend, false }, run);
  }
  else
  {
    if (backend == "Sequential" && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
    {
      backend = "STDThread";
    }
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ this->NumberOfThreads, backend, false }, run);
  }
  if (result == fv::Builder::Failure)
  {
    return "Cannot build the flow volume: " + message + ".";
  }
  if (result == fv::Builder::Aborted)
  {
    output->Initialize();
    return std::string();
  }
  if (ctx.SkippedCells > 0 && ctx.Speak)
  {
    vtkWarningMacro(<< ctx.SkippedCells << " seed cells with fewer than 3 points were skipped.");
  }
  std::istringstream lines(message);
  for (std::string line; ctx.Speak && std::getline(lines, line);)
  {
    if (!line.empty())
    {
      vtkWarningMacro(<< "Flow volume: " << line << ".");
    }
  }
  ctx.Phase = "writing the output";
  // Collective: this rank's contiguous share of the tets (layer order).
  if (ctx.Collective)
  {
    const std::int64_t nt = out.GetNumberOfTets();
    KeepTets(out, nt * ctx.Rank / ctx.Ranks, nt * (ctx.Rank + 1) / ctx.Ranks, opt.Use32BitIds);
  }
  if (seedOutput && ctx.Speak)
  {
    WriteSeed(out.Seed, seedOutput); // S0 as the builder used it: once (on rank 0)
  }
  WriteFlowVolume(out, opt, output);
  this->WriteCounts(ctx, out, output);
  return std::string();
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::WriteCounts(
  const RunContext& ctx, const fv::BuilderOutput& out, vtkUnstructuredGrid* output) const
{
  const fv::BuilderCounters& n = out.Counters;
  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "VelocityEvaluations", n.Integration.Evaluations);
  AddCount(fd, "AcceptedSubSteps", n.Integration.Steps);
  AddCount(fd, "RejectedSubSteps", n.Integration.Rejected);
  AddCount(fd, "ForcedMinimumSubSteps", n.Integration.ForcedMinimum);
  AddCount(fd, "BoundaryRetries", n.Integration.BoundaryRetries);
  AddCount(fd, "StabilityLimitedSubSteps", n.Integration.StabilityLimited);
  AddCount(fd, "Splits", n.Splits);
  AddCount(fd, "SplitsRefusedByCap", n.SplitsRefusedByCap);
  AddCount(fd, "FrozenVertices", n.FrozenVertices());
  AddCount(fd, "VerticesLeftDomain", n.VerticesLeftDomain);
  AddCount(fd, "VerticesInvalidVelocity", n.VerticesInvalidVelocity);
  AddCount(fd, "VerticesStalled", n.VerticesStalled);
  AddCount(fd, "DroppedTets", n.DroppedTets);
  AddCount(fd, "InvertedTets", n.InvertedTets);
  AddCount(fd, "DegenerateSeedTriangles", n.DegenerateSeedTriangles + ctx.SkippedCells);
  AddCount(fd, "SeedVerticesOutside", n.SeedVerticesOutside);
  if (ctx.CollectiveField)
  {
    const fv::CollectiveCounters& c = ctx.CollectiveField->GetCounters();
    AddCount(fd, "CollectiveExchanges", c.Exchanges);
    AddCount(fd, "CollectiveReductions", c.Reductions);
    AddCount(fd, "CollectivePoints", c.Points);
    AddCount(fd, "CollectiveFirstTry", c.FirstTry);
    AddCount(fd, "LocalSamples", c.LocalSamples);
    AddCount(fd, "CollectiveBytes", c.Bytes);
  }
  if (this->SeedType == POLYGON)
  {
    vtkNew<vtkDoubleArray> sn;
    sn->SetName("SeedNormal");
    sn->SetNumberOfComponents(3);
    sn->InsertNextTuple(ctx.NormalUsed);
    fd->AddArray(sn);
  }
  if (output->GetNumberOfCells() == 0)
  {
    // No tetrahedron (the builder warned why): no stray points either; the
    // counts stay, they say what happened.
    vtkNew<vtkFieldData> counts;
    counts->ShallowCopy(fd);
    output->Initialize();
    output->GetFieldData()->ShallowCopy(counts);
  }
}

//------------------------------------------------------------------------------
void vtkFlowVolumeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedType: " << (this->SeedType == SOURCE ? "Source" : "Polygon") << "\n";
  os << indent << "SeedCenter: " << this->SeedCenter[0] << " " << this->SeedCenter[1] << " "
     << this->SeedCenter[2] << "\n";
  os << indent << "SeedNormal: " << this->SeedNormal[0] << " " << this->SeedNormal[1] << " "
     << this->SeedNormal[2] << "\n";
  os << indent << "SeedRadius: " << this->SeedRadius << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
  os << indent << "AlignSeedWithFlow: " << (this->AlignSeedWithFlow ? "On" : "Off") << "\n";
  os << indent << "ClampSeedToBounds: " << (this->ClampSeedToBounds ? "On" : "Off") << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "Integrator: "
     << (this->Integrator == RUNGE_KUTTA_4 ? "RungeKutta4" : "DormandPrince5") << "\n";
  os << indent << "NumberOfSubSteps: " << this->NumberOfSubSteps << "\n";
  os << indent << "AbsoluteTolerance: " << this->AbsoluteTolerance << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "MinimumStepSize: " << this->MinimumStepSize << "\n";
  os << indent << "MaximumStepSize: " << this->MaximumStepSize << "\n";
  os << indent << "MaximumNumberOfSubSteps: " << this->MaximumNumberOfSubSteps << "\n";
  os << indent << "Refinement: " << (this->Refinement ? "On" : "Off") << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "MidpointMethod: " << (this->MidpointMethod == READVECT ? "Readvect" : "Estimate")
     << "\n";
  os << indent << "MaximumNumberOfVertices: " << this->MaximumNumberOfVertices << "\n";
  os << indent << "ComputeDensityScale: " << (this->ComputeDensityScale ? "On" : "Off") << "\n";
  os << indent << "ComputeVolume: " << (this->ComputeVolume ? "On" : "Off") << "\n";
  os << indent << "ComputeSeedPoints: " << (this->ComputeSeedPoints ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "UseAnalyticField: " << (this->UseAnalyticField ? "On" : "Off") << "\n";
}
