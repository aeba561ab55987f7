// A fixed-size array for large buffers that are written whole as soon as they are made: a
// distance transform, a raster, a table filled at once. Fresh memory is mapped by the kernel one
// 4 KB page at a time, at its first write, and on a virtual machine such a fault can cost more
// than the work that writes the page (about 8 us on the project's machine, against about 0.25 us
// per 4 KB when the kernel maps a 2 MB huge page; docs/benchmarks.md). A buffer of `huge_from`
// bytes or more is therefore mapped on its own, aligned to 2 MB and advised as huge pages
// (madvise), so that writing it takes one fault per 2 MB where the kernel allows huge pages, and
// one per 4 KB where it does not. Smaller buffers come from the heap. The elements are left
// uninitialised: the owner writes each before reading it.
// Not for sparse arrays (zeroed_array): mapping the search's node index over willow's key range
// in huge pages made plans slower and their times erratic (docs/design-notes.md).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mhs {

template <class T> class page_buffer {
  // Never constructed nor destroyed element by element: written before it is read.
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "mhs::page_buffer: T must be trivially copyable and destructible");

public:
  static constexpr std::size_t huge_page = std::size_t{2} << 20;
  /// From this size on, page_buffer(n) is mapped on its own (the measured break-even).
  static constexpr std::size_t huge_from = std::size_t{128} << 10;

  page_buffer() = default;
  explicit page_buffer(std::size_t n) : size_(n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= huge_from && map_huge(bytes)) return;
    data_ = static_cast<T*>(std::malloc(bytes == 0 ? 1 : bytes));
    if (!data_) throw std::bad_alloc();
  }
  /// n elements, each `value` (written at once, as the buffers this is for are).
  page_buffer(std::size_t n, const T& value) : page_buffer(n) { std::fill(data_, data_ + n, value); }
  page_buffer(const page_buffer&) = delete;
  page_buffer& operator=(const page_buffer&) = delete;
  page_buffer(page_buffer&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)),
        mapped_(std::exchange(o.mapped_, 0)) {}
  page_buffer& operator=(page_buffer&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      size_ = std::exchange(o.size_, 0);
      mapped_ = std::exchange(o.mapped_, 0);
    }
    return *this;
  }
  ~page_buffer() { release(); }

  std::size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

private:
  /// Maps `bytes` rounded up to 2 MB at a 2 MB boundary, advised as huge pages; false where
  /// that is not possible (the heap then serves).
  bool map_huge(std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t len = (bytes + huge_page - 1) / huge_page * huge_page;
    void* raw = ::mmap(nullptr, len + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                       -1, 0);
    if (raw == MAP_FAILED) return false;
    const auto at = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (at + huge_page - 1) / huge_page * huge_page;
    if (aligned > at) ::munmap(raw, aligned - at); // the unaligned head
    if (const std::size_t tail = at + len + huge_page - (aligned + len); tail > 0)
      ::munmap(reinterpret_cast<void*>(aligned + len), tail);
    ::madvise(reinterpret_cast<void*>(aligned), len, MADV_HUGEPAGE); // advice: may be ignored
    data_ = reinterpret_cast<T*>(aligned);
    mapped_ = len;
    return true;
#else
    (void)bytes;
    return false;
#endif
  }
  void release() {
    if (!data_) return;
#if defined(__linux__)
    if (mapped_) {
      ::munmap(data_, mapped_);
      data_ = nullptr;
      return;
    }
#endif
    std::free(data_);
    data_ = nullptr;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mapped_ = 0; ///< bytes mapped on their own; 0 when the heap serves
};

} // namespace mhs
