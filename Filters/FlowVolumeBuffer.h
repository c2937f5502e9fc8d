// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlowVolumeBuffer.h
 * @brief A growable malloc() buffer whose memory can be handed to a VTK array.
 *
 * The core fills these; the filter gives the memory to vtkAOSDataArrayTemplate
 * with SetArray(..., VTK_DATA_ARRAY_FREE), so the output is never copied.
 */
#ifndef FlowVolumeBuffer_h
#define FlowVolumeBuffer_h

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>

namespace flowvolumes
{

template <typename T>
class Buffer
{
  static_assert(std::is_trivially_copyable<T>::value, "Buffer holds plain values only");

public:
  Buffer() = default;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  ~Buffer() { std::free(this->Data); }

  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  T* data() { return this->Data; }
  const T* data() const { return this->Data; }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }

  void reserve(std::size_t n)
  {
    if (n <= this->Capacity)
    {
      return;
    }
    void* p = std::realloc(this->Data, n * sizeof(T));
    if (!p)
    {
      throw std::bad_alloc();
    }
    this->Data = static_cast<T*>(p);
    this->Capacity = n;
  }

  void push_back(const T& v)
  {
    if (this->Size == this->Capacity)
    {
      this->reserve(this->Capacity < 64 ? 64 : this->Capacity + this->Capacity / 2);
    }
    this->Data[this->Size++] = v;
  }

  /// Grow by n uninitialised values; returns a pointer to the first.
  T* grow(std::size_t n)
  {
    if (this->Size + n > this->Capacity)
    {
      std::size_t c = this->Capacity + this->Capacity / 2;
      this->reserve(c < this->Size + n ? this->Size + n : c);
    }
    T* p = this->Data + this->Size;
    this->Size += n;
    return p;
  }

  void clear() { this->Size = 0; }

  /// Keep the first n elements (n <= size()).
  void truncate(std::size_t n) { this->Size = std::min(n, this->Size); }

  /// Give the memory away (shrunk to fit); the buffer becomes empty. The
  /// caller frees it with free(). Returns nullptr when empty.
  T* release()
  {
    T* p = this->Data;
    if (p && this->Size<this->Capacity&& this->Size> 0)
    {
      void* q = std::realloc(p, this->Size * sizeof(T));
      if (q)
      {
        p = static_cast<T*>(q);
      }
    }
    if (this->Size == 0)
    {
      std::free(p);
      p = nullptr;
    }
    this->Data = nullptr;
    this->Size = this->Capacity = 0;
    return p;
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
};

} // namespace flowvolumes

#endif
