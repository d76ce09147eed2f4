#include "io/AtomicFile.h"

#include "model/Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

namespace hairdig {

AtomicFile::AtomicFile(std::string path, bool binary)
    : path_(std::move(path)), tmp_(path_ + ".tmp-" + std::to_string(::getpid())) {
  out_.open(tmp_, binary ? (std::ios::out | std::ios::binary | std::ios::trunc) : (std::ios::out | std::ios::trunc));
  if (!out_) throw std::runtime_error(path_ + ": cannot create file for writing (" + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  out_.close();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot move the written file into place (" + std::strerror(errno) + ")");
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  AtomicFile f(path);
  f.stream().write(bytes.data(), std::streamsize(bytes.size()));
  f.commit();
}

std::string readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throwInputError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInputError(path, "cannot open file (" + std::string(std::strerror(errno)) + ")");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace hairdig
