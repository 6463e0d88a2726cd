#pragma once
/// \file state_archive.hpp
/// Binary archives of analysis state for checkpoints (`chord run --checkpoint-every N`,
/// `chord resume`). Doubles are stored as their bytes, so a restored state is the saved one
/// to the last bit.
///
/// One function lists a class's state for both directions: write
///
///     template <class Archive, class Self>
///     static void io(Archive& ar, Self& self) { ar(self.committed_, self.trial_); }
///
/// and StateWriter calls it with `Self = const T` (reads the members), StateReader with
/// `Self = T` (assigns them). Arithmetic types, enums, std::string, std::vector,
/// std::array, std::pair, std::optional and Eigen matrices are handled here.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace chord {

/// A checkpoint that cannot be read back (truncated, from another build, corrupt).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace archive_detail {
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_array : std::false_type {};
template <class T, std::size_t N>
struct is_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_pair : std::false_type {};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type {};
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
constexpr bool is_eigen = std::is_base_of_v<Eigen::PlainObjectBase<T>, T>;
}  // namespace archive_detail

class StateWriter {
 public:
  static constexpr bool saving = true;

  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }
  /// A nested state written by an element for another object (a material, a curve).
  void bytes(const std::string& nested) { put(nested); }

  const std::string& data() const { return data_; }
  std::string take() { return std::move(data_); }

 private:
  void raw(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }

  template <class T>
  void put(const T& v) {
    using namespace archive_detail;
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      put(static_cast<std::uint64_t>(v.size()));
      raw(v.data(), v.size());
    } else if constexpr (is_vector<T>::value) {
      put(static_cast<std::uint64_t>(v.size()));
      for (const auto& x : v) put(x);
    } else if constexpr (is_array<T>::value) {
      for (const auto& x : v) put(x);
    } else if constexpr (is_pair<T>::value) {
      put(v.first);
      put(v.second);
    } else if constexpr (is_optional<T>::value) {
      put(v.has_value());
      if (v) put(*v);
    } else if constexpr (is_eigen<T>) {
      put(static_cast<std::int64_t>(v.rows()));
      put(static_cast<std::int64_t>(v.cols()));
      raw(v.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(v.size()));
    } else {
      T::io(*this, v);
    }
  }

  std::string data_;
};

class StateReader {
 public:
  static constexpr bool saving = false;

  /// Reads `data`, which must outlive the reader; `what` names it in errors.
  StateReader(const std::string& data, std::string what) : data_(data), what_(std::move(what)) {}

  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  std::string bytes() {
    std::string nested;
    get(nested);
    return nested;
  }
  bool at_end() const { return pos_ == data_.size(); }
  /// Throws CheckpointError unless everything was read.
  void expect_end() const {
    if (!at_end()) fail("unread bytes at the end");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError(what_ + ": " + why);
  }

 private:
  void raw(void* p, std::size_t n) {
    if (n > data_.size() - pos_) fail("truncated");
    std::memcpy(p, data_.data() + pos_, n);
    pos_ += n;
  }

  template <class T>
  void get(T& v) {
    using namespace archive_detail;
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      v.resize(size());
      raw(v.data(), v.size());
    } else if constexpr (is_vector<T>::value) {
      // Objects already there are read in place (a material keeps its identity); a vector
      // of another length is resized when its elements can be made empty.
      const std::size_t n = size();
      if (v.size() != n) {
        if constexpr (std::is_default_constructible_v<typename T::value_type>)
          v.resize(n);
        else
          fail("a list of " + std::to_string(n) + " states for " + std::to_string(v.size()) +
               " objects");
      }
      for (auto& x : v) get(x);
    } else if constexpr (is_array<T>::value) {
      for (auto& x : v) get(x);
    } else if constexpr (is_pair<T>::value) {
      get(v.first);
      get(v.second);
    } else if constexpr (is_optional<T>::value) {
      bool has = false;
      get(has);
      if (has) {
        v.emplace();
        get(*v);
      } else {
        v.reset();
      }
    } else if constexpr (is_eigen<T>) {
      std::int64_t rows = 0, cols = 0;
      get(rows);
      get(cols);
      if (rows < 0 || cols < 0 ||
          (T::RowsAtCompileTime != Eigen::Dynamic && rows != T::RowsAtCompileTime) ||
          (T::ColsAtCompileTime != Eigen::Dynamic && cols != T::ColsAtCompileTime) ||
          static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > data_.size())
        fail("matrix of the wrong size");
      v.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
      raw(v.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(v.size()));
    } else {
      T::io(*this, v);
    }
  }

  std::size_t size() {
    std::uint64_t n = 0;
    get(n);
    if (n > data_.size() - pos_) fail("length past the end");
    return static_cast<std::size_t>(n);
  }

  const std::string& data_;
  std::string what_;
  std::size_t pos_ = 0;
};

/// The state of an object with its own save_state()/load_state() (a material inside an
/// element, a joint curve), as one nested record: `ar` is a StateWriter or a StateReader.
template <class Archive, class Object>
void nested_state(Archive& ar, Object& object, const char* what) {
  if constexpr (Archive::saving) {
    StateWriter inner;
    if (!object.save_state(inner))
      throw CheckpointError(std::string(what) +
                            " cannot be checkpointed (its plugin does not save its state)");
    ar.bytes(inner.data());
  } else {
    const std::string bytes = ar.bytes();
    StateReader inner(bytes, what);
    object.load_state(inner);
    inner.expect_end();
  }
}

}  // namespace chord
