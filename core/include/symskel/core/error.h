// Errors thrown by SymSkel. Bad input and I/O failures are exceptions with a message a user can act on;
// cancellation and non-convergence are reported as a status in the stage results instead.
#pragma once

#include <stdexcept>
#include <string>

namespace symskel {

/// Base of every exception SymSkel throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input (a file, a skeleton, a parameter value) cannot be used: unreadable, malformed or degenerate.
/// The message names the file and place where known and says what was expected. The CLI exits with code 3.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A parameter name or value given by the user is invalid (unknown name, out of range). CLI exit code 2.
class ParameterError : public Error {
 public:
  using Error::Error;
};

/// Writing an output failed (disk full, permission, refusing to overwrite an input). CLI exit code 1.
class OutputError : public Error {
 public:
  using Error::Error;
};

}  // namespace symskel
