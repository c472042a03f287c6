// Raw binary writing and reading of a model's state, for save_state / load_state.
//
// Values are written as their bytes (the same machine writes and reads a restart), each
// object's block behind a tag, so that a state file of another model or a truncated one
// is refused instead of read into the wrong fields.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace graindamp::binary
{
  template <class T>
  void
  write(std::ostream &out, const T &value)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    out.write(reinterpret_cast<const char *>(&value), sizeof(T));
  }

  template <class T>
  T
  read(std::istream &in)
  {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    in.read(reinterpret_cast<char *>(&value), sizeof(T));
    if (!in)
      throw std::runtime_error("state file ends early");
    return value;
  }

  // A contiguous array of trivially copyable values with data(), size() and resize(n):
  // std::vector (any allocator) or an Eigen vector. Written as its size, then its values.
  template <class Array>
  void
  write_vector(std::ostream &out, const Array &v)
  {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(v.data())>>;
    static_assert(std::is_trivially_copyable_v<T>);
    write<std::size_t>(out, static_cast<std::size_t>(v.size()));
    out.write(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(T));
  }

  // Reads what write_vector wrote; with `expected_size`, refuses another size.
  template <class Array>
  void
  read_vector(std::istream &in, Array &v, const long expected_size = -1)
  {
    using T                = std::remove_pointer_t<decltype(v.data())>;
    const std::size_t size = read<std::size_t>(in);
    if (expected_size >= 0 && size != static_cast<std::size_t>(expected_size))
      throw std::runtime_error("state file: a vector of " + std::to_string(size) +
                               " values where " + std::to_string(expected_size) + " were expected");
    v.resize(size);
    in.read(reinterpret_cast<char *>(v.data()), v.size() * sizeof(T));
    if (!in)
      throw std::runtime_error("state file ends early");
  }

  inline void
  write_tag(std::ostream &out, const std::string &tag)
  {
    write<std::size_t>(out, tag.size());
    out.write(tag.data(), tag.size());
  }

  // Refuses a block whose tag is not `tag`.
  inline void
  expect_tag(std::istream &in, const std::string &tag)
  {
    const std::size_t n = read<std::size_t>(in);
    std::string       found(n < 256 ? n : 0, '\0');
    in.read(found.data(), found.size());
    if (!in || found != tag)
      throw std::runtime_error("state file: expected a '" + tag + "' block");
  }
} // namespace graindamp::binary
