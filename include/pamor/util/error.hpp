// Errors raised by the offline parts of the core (file loading, parsing). The real-time path
// never throws: it reports through return values.
#pragma once

#include <stdexcept>
#include <string>

namespace pamor {

/// Every error the core raises: one human-readable line that names the file (and line) at fault.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace pamor
