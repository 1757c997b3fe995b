// One error policy for the whole toolchain: typed exceptions inside the libraries, caught at the
// CLI boundary and printed as one sentence (file, line or key, what was expected), exit code != 0.
#pragma once

#include <stdexcept>
#include <string>

namespace meshes {

/// Base of every error the toolchain reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user's input is wrong: a file, a key, a value.
class InputError : public Error {
 public:
  using Error::Error;
};

/// The geometry is unusable: an open hull, overlapping components, nothing under water.
class GeometryError : public Error {
 public:
  using Error::Error;
};

/// A file cannot be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace meshes
