// AtomicFile: writers write to "<path>.tmp-<pid>" and rename over the target on commit(), so a
// crash or an error never leaves a half-written file. Destroying an uncommitted AtomicFile
// removes the temporary.
#pragma once

#include <fstream>
#include <string>

namespace hairdig {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path, bool binary = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, checks the stream, renames into place; throws std::runtime_error on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes a whole buffer atomically.
void writeFileAtomically(const std::string& path, const std::string& bytes);
// Reads a whole file; throws InputError "path: cannot open" when missing/unreadable.
std::string readWholeFile(const std::string& path);

}  // namespace hairdig
