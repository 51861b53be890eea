// lecosim::coupler - a non-owning view of contiguous memory (std::span is C++20).
#pragma once

#include <cassert>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace lecosim::coupler {

/// Pointer + size, as the host codes hand over their arrays (no copy). Converts implicitly from
/// any container with data() and size() (std::vector, std::array, Eigen::VectorXd).
template <class T>
class Span {
 public:
  constexpr Span() = default;
  constexpr Span(T* data, std::size_t size) : data_(data), size_(size) {}
  /// A view of a container; a temporary only for a view of const (it outlives a call's arguments).
  template <
      class Container, class C = std::remove_reference_t<Container>,
      class = std::enable_if_t<!std::is_same_v<std::remove_cv_t<C>, Span> &&
                               std::is_convertible_v<decltype(std::declval<C&>().data()), T*> &&
                               (std::is_const_v<T> || std::is_lvalue_reference_v<Container>)>>
  constexpr Span(Container&& c)  // NOLINT(google-explicit-constructor): implicit by design
      : data_(c.data()), size_(static_cast<std::size_t>(c.size())) {}

  constexpr T* data() const { return data_; }
  constexpr std::size_t size() const { return size_; }
  constexpr bool empty() const { return size_ == 0; }
  constexpr T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  constexpr T* begin() const { return data_; }
  constexpr T* end() const { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace lecosim::coupler
