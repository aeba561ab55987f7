// An array indexed by key that reads as zero until written: the open lists' positions, the
// keyed node table's index over a problem's dense key range and the direct table's stamps.
// The block comes from calloc, whose large blocks are fresh pages that the kernel maps only when
// they are first touched. A search that visits a corridor of a large map then pays for the
// corridor, not for the map: a vector filled with a sentinel would write every page of the key
// range, for each queue, before the first expansion. Users store their values shifted so that
// zero means "none".
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace mhs {

template <class T> class zeroed_array {
  static_assert(std::is_trivially_copyable_v<T>, "mhs::zeroed_array: T must be trivially copyable");

public:
  zeroed_array() = default;
  zeroed_array(const zeroed_array& o) : zeroed_array() {
    reserve(o.size_);
    if (o.size_) std::memcpy(data_.get(), o.data_.get(), o.size_ * sizeof(T));
  }
  zeroed_array& operator=(const zeroed_array& o) {
    if (this != &o) *this = zeroed_array(o);
    return *this;
  }
  zeroed_array(zeroed_array&& o) noexcept
      : data_(std::move(o.data_)), size_(std::exchange(o.size_, 0)) {}
  zeroed_array& operator=(zeroed_array&& o) noexcept {
    data_ = std::move(o.data_);
    size_ = std::exchange(o.size_, 0);
    return *this;
  }

  std::size_t size() const { return size_; }
  T operator[](std::size_t i) const { return data_.get()[i]; }
  T& operator[](std::size_t i) { return data_.get()[i]; }

  /// Every index reads zero again (the size stays).
  void zero() {
    if (size_) std::memset(data_.get(), 0, size_ * sizeof(T));
  }

  /// Makes index i valid, at least doubling the size when it grows (what it held is kept).
  void ensure(std::size_t i) {
    if (i >= size_) reserve(std::max({i + 1, 2 * size_, std::size_t{1024}}));
  }

  /// Makes every index below n valid. Reserving a known bound once, before any write, keeps the
  /// untouched pages unmapped; growing later copies what is held.
  void reserve(std::size_t n) {
    if (n <= size_) return;
    auto* p = static_cast<T*>(std::calloc(n, sizeof(T)));
    if (!p) throw std::bad_alloc();
    if (size_) std::memcpy(p, data_.get(), size_ * sizeof(T));
    data_.reset(p);
    size_ = n;
  }

private:
  struct free_deleter {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, free_deleter> data_;
  std::size_t size_ = 0;
};

} // namespace mhs
