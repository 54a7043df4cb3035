// A new output folder written whole or not at all: everything goes into FINAL.partial, which
// commit() renames to FINAL; destroyed uncommitted (an error, a full disk), it removes the partial
// folder. FINAL must not exist yet. Used by `study make` and `quantize`.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include "pamor/util/error.hpp"

namespace pamor::cli {

class PartialFolder {
 public:
  /// Creates FINAL.partial (an old one from a killed run is removed first). Throws pamor::Error if
  /// FINAL exists or the folder cannot be made; `what` names the command in the messages.
  PartialFolder(std::string final_dir, const std::string& what) : final_(std::move(final_dir)), path_(final_ + ".partial") {
    std::error_code ec;
    if (std::filesystem::exists(final_, ec)) throw Error(final_ + ": already exists (" + what + " writes a new folder)");
    std::filesystem::remove_all(path_, ec);
    std::filesystem::create_directories(path_, ec);
    if (ec) throw Error(path_ + ": cannot create (" + ec.message() + ")");
  }
  ~PartialFolder() {
    std::error_code ec;
    if (!committed_) std::filesystem::remove_all(path_, ec);
  }
  PartialFolder(const PartialFolder&) = delete;
  PartialFolder& operator=(const PartialFolder&) = delete;

  /// Where to write: FINAL.partial.
  const std::string& path() const noexcept { return path_; }
  /// Moves the finished folder into place; throws pamor::Error (and the partial folder goes) if it cannot.
  void commit() {
    std::error_code ec;
    std::filesystem::rename(path_, final_, ec);
    if (ec) throw Error(final_ + ": cannot move the finished folder into place (" + ec.message() + ")");
    committed_ = true;
  }

 private:
  std::string final_, path_;
  bool committed_ = false;
};

}  // namespace pamor::cli
