#pragma once
//! A work array of n values that are not initialised, for the per-particle
//! arrays that a parallel loop fills before anything reads them: a
//! std::vector of n would first value-initialise every element on one
//! thread, a serial pass over every particle at each call.
#include <cstddef>
#include <memory>
#include <type_traits>

namespace virial {

template <class T>
class UninitializedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "UninitializedArray holds plain values only");

 public:
  explicit UninitializedArray(std::size_t n) : data_(std::allocator<T>{}.allocate(n)), n_(n) {}
  ~UninitializedArray() { std::allocator<T>{}.deallocate(data_, n_); }
  UninitializedArray(const UninitializedArray&) = delete;
  UninitializedArray& operator=(const UninitializedArray&) = delete;

  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return n_; }

 private:
  T* data_;
  std::size_t n_;
};

}  // namespace virial
