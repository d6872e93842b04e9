#pragma once
/// @file
/// Exception types. Bad user input (configs, flags, URDF, data files) throws one of these with a
/// message that says what was expected, what was found and where. Apps map them to exit codes
/// (see exit_code()).
#include <stdexcept>
#include <string>

namespace selfmodel {

/// Base of every selfmodel exception.
class Error : public std::runtime_error {
 public:
  /// An exception whose message is `what` (what was expected, what was found, where).
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A configuration file, --set override or option struct is invalid (unknown key, wrong type,
/// out-of-range value). Message names the file/line or key and the allowed range.
class ConfigError : public Error {
 public:
  /// Constructs with message `what` (see Error).
  using Error::Error;
};

/// A robot description (URDF or robot YAML) is invalid. Message names the file, element and rule.
class RobotError : public Error {
 public:
  /// Constructs with message `what` (see Error).
  using Error::Error;
};

/// A data, model or policy file is unreadable, truncated, corrupt or of the wrong kind/version.
class FormatError : public Error {
 public:
  /// Constructs with message `what` (see Error).
  using Error::Error;
};

/// An I/O operation failed (cannot create, write or rename a file; refusing to overwrite a run).
class IoError : public Error {
 public:
  /// Constructs with message `what` (see Error).
  using Error::Error;
};

/// Process exit codes used by every app: 0 success, 1 unexpected internal error,
/// 2 bad command line or config, 3 bad robot description, 4 bad data/model file, 5 I/O failure.
enum class ExitCode : int { kOk = 0, kInternal = 1, kConfig = 2, kRobot = 3, kFormat = 4, kIo = 5 };

}  // namespace selfmodel
