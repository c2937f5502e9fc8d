// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFlowVolumeHostBudget
 * @brief The host allocations of one vtkFlowVolumeMapper upload, counted
 * against an optional limit (vtkFlowVolumeMapper::MaximumHostBytes).
 *
 * Every buffer the upload prepares on the host is reserved through this
 * budget and freed through it. Exceeding the limit throws std::bad_alloc, as
 * a failed allocation does, so both are handled in one place; the request
 * under way and the bytes held are then named in the error. The peak is the
 * mapper's LastHostPeakBytes. Plain C++, no OpenGL.
 */
#ifndef vtkFlowVolumeHostBudget_h
#define vtkFlowVolumeHostBudget_h

#include <vtkType.h> // for vtkIdType

#include <algorithm> // for std::max
#include <cstddef>   // for std::size_t
#include <new>       // for std::bad_alloc
#include <vector>    // for std::vector

class vtkFlowVolumeHostBudget
{
public:
  /// Most bytes held at once; 0 (the default): no limit but the system's.
  vtkIdType Limit = 0;
  /// Bytes held now.
  vtkIdType Used = 0;
  /// Most bytes held at once so far.
  vtkIdType Peak = 0;
  /// The allocation under way (named when it fails); 0 between allocations.
  vtkIdType Request = 0;

  /// Announces an allocation of `bytes`: throws std::bad_alloc beyond the limit.
  void Take(vtkIdType bytes)
  {
    this->Request = bytes;
    if (this->Limit > 0 && this->Used + bytes > this->Limit)
    {
      throw std::bad_alloc();
    }
  }

  /// Counts an allocation of `bytes` announced by Take as done.
  void Taken(vtkIdType bytes)
  {
    this->Used += bytes;
    this->Peak = std::max(this->Peak, this->Used);
    this->Request = 0;
  }

  /// Reserves room for `n` elements in the empty vector `v`.
  template <class T>
  void Reserve(std::vector<T>& v, vtkIdType n)
  {
    const vtkIdType bytes = n * static_cast<vtkIdType>(sizeof(T));
    this->Take(bytes);
    v.reserve(static_cast<std::size_t>(n));
    this->Taken(bytes);
  }

  /// Sets `v` to `n` false bits (counted as n / 8 + 1 bytes).
  void Bits(std::vector<bool>& v, vtkIdType n)
  {
    this->Take(n / 8 + 1);
    v.assign(static_cast<std::size_t>(n), false);
    this->Taken(n / 8 + 1);
  }

  /// Frees `v` (its capacity was counted when it was reserved).
  template <class T>
  void Free(std::vector<T>& v)
  {
    this->Used -= static_cast<vtkIdType>(v.capacity() * sizeof(T));
    std::vector<T>().swap(v);
  }
};

#endif
