// A fixed-size array for large buffers that are written whole as soon as they are made: a
// distance transform, a raster, a table filled at once. Fresh memory is mapped by the kernel one
// 4 KB page at a time, at its first write, and on a virtual machine such a fault can cost more
// than the work that writes the page (about 8 us on the project's machine, against about 0.25 us
// per 4 KB when the kernel maps a 2 MB huge page; docs/benchmarks.md). A buffer of
// `huge_page_from` bytes or more is therefore mapped on its own, aligned to 2 MB and advised as
// huge pages (madvise), so that writing it takes one fault per 2 MB where the kernel allows huge
// pages, and one per 4 KB where it does not. Smaller buffers come from the heap. The elements are left
// uninitialised: the owner writes each before reading it.
// page_allocator applies the rule to containers that grow, from a whole huge page on.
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

/// Bytes from which a buffer is mapped on its own in huge pages (the measured break-even).
inline constexpr std::size_t huge_page_from = std::size_t{128} << 10;
inline constexpr std::size_t huge_page = std::size_t{2} << 20;

/// `bytes` rounded up to whole huge pages: the length map_huge_pages maps.
constexpr std::size_t huge_page_length(std::size_t bytes) {
  return (bytes + huge_page - 1) / huge_page * huge_page;
}

/// Maps `bytes` rounded up to 2 MB at a 2 MB boundary, advised as huge pages (advice the
/// kernel may ignore), and sets `mapped` to the length to unmap; nullptr where no mapping can be
/// had (or off Linux).
inline void* map_huge_pages(std::size_t bytes, std::size_t& mapped) {
  mapped = 0;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::size_t len = huge_page_length(bytes);
  void* raw = ::mmap(nullptr, len + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto at = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (at + huge_page - 1) / huge_page * huge_page;
  if (aligned > at) ::munmap(raw, aligned - at); // the unaligned head
  if (const std::size_t tail = at + len + huge_page - (aligned + len); tail > 0)
    ::munmap(reinterpret_cast<void*>(aligned + len), tail);
  ::madvise(reinterpret_cast<void*>(aligned), len, MADV_HUGEPAGE);
  mapped = len;
  return reinterpret_cast<void*>(aligned);
#else
  (void)bytes;
  return nullptr;
#endif
}

/// Frees what map_huge_pages mapped (`mapped` bytes) or, with mapped 0, what malloc gave.
inline void release_pages(void* p, std::size_t mapped) {
  if (!p) return;
#if defined(__linux__)
  if (mapped) {
    ::munmap(p, mapped);
    return;
  }
#endif
  std::free(p);
}

template <class T> class page_buffer {
  // Never constructed nor destroyed element by element: written before it is read.
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "mhs::page_buffer: T must be trivially copyable and destructible");

public:
  page_buffer() = default;
  explicit page_buffer(std::size_t n) : size_(n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= huge_page_from) data_ = static_cast<T*>(map_huge_pages(bytes, mapped_));
    if (data_) return;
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
      release_pages(data_, mapped_);
      data_ = std::exchange(o.data_, nullptr);
      size_ = std::exchange(o.size_, 0);
      mapped_ = std::exchange(o.mapped_, 0);
    }
    return *this;
  }
  ~page_buffer() { release_pages(data_, mapped_); }

  std::size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mapped_ = 0; ///< bytes mapped on their own; 0 when the heap serves
};

/// The same rule as an allocator, for containers that grow: a block of a huge page or more is
/// mapped on its own in huge pages, a smaller one comes from the heap. (From huge_page_from on,
/// small maps' plans took 10% longer: every block of 128 KB cost a 2 MB page, and none was
/// reused from one plan to the next as the heap's blocks are.) Growth by
/// doubling writes every new block whole (the copy, then the new elements), which is what
/// page_buffer is for; the radix heap's buckets, which grow to megabytes in a table of millions
/// of cells, took some 6,000 page faults of a willow plan this way on 4 KB pages.
/// Stateless: whether a block was mapped follows from its size, so a mapping that fails falls
/// back to plain pages of its own rather than to the heap.
template <class T> struct page_allocator {
  using value_type = T;
  page_allocator() = default;
  template <class U> page_allocator(const page_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (!mapped(bytes)) {
      if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    std::size_t len = 0;
    if (void* p = map_huge_pages(bytes, len)) return static_cast<T*>(p);
#if defined(__linux__)
    void* p = ::mmap(nullptr, huge_page_length(bytes), PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p != MAP_FAILED) return static_cast<T*>(p);
#endif
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    release_pages(p, mapped(bytes) ? huge_page_length(bytes) : 0);
  }
  /// Whether a block of `bytes` is mapped on its own: from a huge page on, where mmap exists
  /// (elsewhere the heap serves every block, as release_pages frees them).
  static bool mapped(std::size_t bytes) {
#if defined(__linux__)
    return bytes >= huge_page;
#else
    (void)bytes;
    return false;
#endif
  }

  template <class U> bool operator==(const page_allocator<U>&) const noexcept { return true; }
};

} // namespace mhs
