// SPDX-License-Identifier: BSD-3-Clause
#include "FlowVolumeStructuredFields.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkRectilinearGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace flowvolumes
{
namespace datasetfield
{
namespace
{

/**
 * The field of a vtkImageData: index = Inverse (x - origin) - ExtentMin,
 * Inverse = (D diag(spacing))^-1 with D the direction matrix; an
 * axis-aligned 3D image with point vectors takes an unrolled path.
 */
template <typename T>
class ImageField : public Leaf
{
public:
  ImageField(vtkImageData* img, VectorArray<T>&& vectors, bool cell)
    : Vectors(std::move(vectors))
    , CellVectors(cell)
  {
    img->GetDimensions(this->Dimensions);
    const int* ext = img->GetExtent();
    const double* origin = img->GetOrigin();
    const double* spacing = img->GetSpacing();
    // index (relative to the extent) = Inverse (x - origin) - ExtentMin,
    // Inverse = M^-1, M = D diag(spacing)
    vtkNew<vtkMatrix3x3> m;
    m->DeepCopy(img->GetDirectionMatrix());
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m->SetElement(r, c, m->GetElement(r, c) * spacing[c]);
      }
    }
    m->Invert();
    bool finite = true;
    for (int r = 0; r < 3; ++r)
    {
      this->Origin[r] = origin[r];
      this->ExtentMin[r] = ext[2 * r];
      for (int c = 0; c < 3; ++c)
      {
        this->Inverse[3 * r + c] = m->GetElement(r, c);
        finite = finite && std::isfinite(this->Inverse[3 * r + c]);
      }
    }
    if (!finite || !(std::abs(vtkMatrix3x3::Determinant(m->GetData())) > 1e-300))
    {
      // The determinant of D diag(spacing) over- or underflowed (spacing
      // near 1e±100): M^-1 = diag(1 / spacing) D^-1, D being well scaled.
      m->DeepCopy(img->GetDirectionMatrix());
      m->Invert();
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          this->Inverse[3 * r + c] = m->GetElement(r, c) / spacing[r];
        }
      }
    }
    img->GetBounds(this->Bounds);
    this->AxisAligned = this->Inverse[1] == 0.0 && this->Inverse[2] == 0.0 &&
      this->Inverse[3] == 0.0 && this->Inverse[5] == 0.0 && this->Inverse[6] == 0.0 &&
      this->Inverse[7] == 0.0;
    this->Fast = this->AxisAligned && !this->CellVectors && this->Dimensions[0] > 1 &&
      this->Dimensions[1] > 1 && this->Dimensions[2] > 1;
  }

  /// Axis-aligned 3D grid with point vectors: the common case, unrolled.
  SampleStatus SampleFast(const double x[3], double v[3], FieldCache& cache) const
  {
    const int nx = this->Dimensions[0], ny = this->Dimensions[1], nz = this->Dimensions[2];
    const double fx = (x[0] - this->Origin[0]) * this->Inverse[0] - this->ExtentMin[0];
    const double fy = (x[1] - this->Origin[1]) * this->Inverse[4] - this->ExtentMin[1];
    const double fz = (x[2] - this->Origin[2]) * this->Inverse[8] - this->ExtentMin[2];
    if (!(fx >= 0.0 && fx <= nx - 1 && fy >= 0.0 && fy <= ny - 1 && fz >= 0.0 && fz <= nz - 1))
    {
      return SampleStatus::Outside;
    }
    const int i = std::min(static_cast<int>(fx), nx - 2);
    const int j = std::min(static_cast<int>(fy), ny - 2);
    const int k = std::min(static_cast<int>(fz), nz - 2);
    // On the upper face of the image the cell below answers (u = 1); the
    // whole field (and so a neighbouring piece) takes the cell above.
    cache.Claim = (fx >= nx - 1 || fy >= ny - 1 || fz >= nz - 1) ? 1.0 : -HUGE_VAL;
    const double u = fx - i, w = fy - j, t = fz - k;
    const long long sy = 3LL * nx, sz = 3LL * nx * ny;
    const T* p = this->Vectors.GetData() +
      3 * (i + static_cast<long long>(nx) * (j + static_cast<long long>(ny) * k));
    for (int c = 0; c < 3; ++c)
    {
      const double c00 = p[c] + u * (p[c + 3] - p[c]);
      const double c10 = p[c + sy] + u * (p[c + sy + 3] - p[c + sy]);
      const double c01 = p[c + sz] + u * (p[c + sz + 3] - p[c + sz]);
      const double c11 = p[c + sy + sz] + u * (p[c + sy + sz + 3] - p[c + sy + sz]);
      const double c0 = c00 + w * (c10 - c00);
      const double c1 = c01 + w * (c11 - c01);
      v[c] = c0 + t * (c1 - c0);
    }
    return Check(v);
  }

  SampleStatus Sample(
    const double x[3], double /*t*/, double v[3], FieldCache& cache) const override
  {
    if (this->Fast)
    {
      return this->SampleFast(x, v, cache);
    }
    cache.Claim = -HUGE_VAL;
    const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    int i[3];
    double f[3];
    for (int r = 0; r < 3; ++r)
    {
      const double xi = (this->AxisAligned ? this->Inverse[4 * r] * d[r]
                                           : this->Inverse[3 * r] * d[0] +
                              this->Inverse[3 * r + 1] * d[1] + this->Inverse[3 * r + 2] * d[2]) -
        this->ExtentMin[r];
      if (!Axis(xi, this->Dimensions[r], i[r], f[r]))
      {
        return SampleStatus::Outside;
      }
      if (xi >= this->Dimensions[r] - 1)
      {
        cache.Claim = 1.0; // on the upper face: the next piece's cell first
      }
    }
    Interpolate(this->Vectors, this->CellVectors, this->Dimensions, i, f, v);
    return Check(v);
  }

  long long CellOf(const double x[3], const FieldCache&) const override
  {
    const double d[3] = { x[0] - this->Origin[0], x[1] - this->Origin[1], x[2] - this->Origin[2] };
    long long id = 0, stride = 1;
    for (int r = 0; r < 3; ++r)
    {
      const double xi = this->Inverse[3 * r] * d[0] + this->Inverse[3 * r + 1] * d[1] +
        this->Inverse[3 * r + 2] * d[2] - this->ExtentMin[r];
      int i0;
      double f;
      if (!Axis(xi, this->Dimensions[r], i0, f))
      {
        return -1;
      }
      id += stride * i0;
      stride *= std::max(1, this->Dimensions[r] - 1);
    }
    return id;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  VectorArray<T> Vectors;
  bool CellVectors;  ///< the vectors are cell data (piecewise constant)
  int Dimensions[3]; ///< points per axis
  double Origin[3];
  double ExtentMin[3]; ///< the first index of the extent per axis
  double Inverse[9];   ///< (D diag(spacing))^-1, row-major
  double Bounds[6];
  bool AxisAligned = false; ///< Inverse is diagonal
  bool Fast = false;        ///< axis-aligned 3D image with point vectors: SampleFast
};

/**
 * The field of a vtkRectilinearGrid: a binary search per axis over its
 * coordinates, then trilinear interpolation.
 */
template <typename T>
class RectilinearField : public Leaf
{
public:
  RectilinearField(vtkRectilinearGrid* grid, VectorArray<T>&& vectors, bool cell)
    : Vectors(std::move(vectors))
    , CellVectors(cell)
  {
    grid->GetDimensions(this->Dimensions);
    vtkDataArray* c[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    for (int r = 0; r < 3; ++r)
    {
      this->Coordinates[r].resize(this->Dimensions[r]);
      for (int k = 0; k < this->Dimensions[r]; ++k)
      {
        this->Coordinates[r][k] = c[r]->GetComponent(k, 0);
      }
    }
    grid->GetBounds(this->Bounds);
  }

  SampleStatus Sample(const double x[3], double /*t*/, double v[3], FieldCache&) const override
  {
    int i[3];
    double f[3];
    for (int r = 0; r < 3; ++r)
    {
      const std::vector<double>& c = this->Coordinates[r];
      const int n = this->Dimensions[r];
      if (n == 1)
      {
        if (!(std::abs(x[r] - c[0]) <= 1e-9 * (1.0 + std::abs(c[0]))))
        {
          return SampleStatus::Outside;
        }
        i[r] = 0;
        f[r] = 0.0;
        continue;
      }
      if (!(x[r] >= c.front() && x[r] <= c.back()))
      {
        return SampleStatus::Outside;
      }
      const int k = static_cast<int>(std::upper_bound(c.begin(), c.end(), x[r]) - c.begin()) - 1;
      i[r] = std::min(std::max(k, 0), n - 2);
      const double h = c[i[r] + 1] - c[i[r]];
      f[r] = h > 0.0 ? (x[r] - c[i[r]]) / h : 0.0;
    }
    Interpolate(this->Vectors, this->CellVectors, this->Dimensions, i, f, v);
    return Check(v);
  }

  long long CellOf(const double x[3], const FieldCache&) const override
  {
    long long id = 0, stride = 1;
    for (int r = 0; r < 3; ++r)
    {
      const std::vector<double>& c = this->Coordinates[r];
      const int n = this->Dimensions[r];
      const int k = static_cast<int>(std::upper_bound(c.begin(), c.end(), x[r]) - c.begin()) - 1;
      id += stride * std::min(std::max(k, 0), std::max(0, n - 2));
      stride *= std::max(1, n - 1);
    }
    return id;
  }

  void GetBounds(double b[6]) const override { std::copy(this->Bounds, this->Bounds + 6, b); }

private:
  VectorArray<T> Vectors;
  bool CellVectors;                   ///< the vectors are cell data (piecewise constant)
  int Dimensions[3];                  ///< points per axis
  std::vector<double> Coordinates[3]; ///< the coordinates of each axis, increasing
  double Bounds[6];
};

} // namespace

template <typename T>
std::unique_ptr<Leaf> NewImageField(vtkImageData* image, VectorArray<T>&& vectors, bool cell)
{
  return std::make_unique<ImageField<T>>(image, std::move(vectors), cell);
}

template <typename T>
std::unique_ptr<Leaf> NewRectilinearField(
  vtkRectilinearGrid* grid, VectorArray<T>&& vectors, bool cell)
{
  return std::make_unique<RectilinearField<T>>(grid, std::move(vectors), cell);
}

template std::unique_ptr<Leaf> NewImageField<float>(vtkImageData*, VectorArray<float>&&, bool);
template std::unique_ptr<Leaf> NewImageField<double>(vtkImageData*, VectorArray<double>&&, bool);
template std::unique_ptr<Leaf> NewRectilinearField<float>(
  vtkRectilinearGrid*, VectorArray<float>&&, bool);
template std::unique_ptr<Leaf> NewRectilinearField<double>(
  vtkRectilinearGrid*, VectorArray<double>&&, bool);

} // namespace datasetfield
} // namespace flowvolumes
