#include "staging_io_system.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <assimp/IOStream.hpp>

namespace screwmesh::export_ {

namespace {

// A FILE* whose every write, flush and close is checked; the first failure is kept as
// "FILE: reason" in `failure`.
class CheckedStream : public Assimp::IOStream {
 public:
  CheckedStream(std::FILE* f, std::string shown, std::string& failure)
      : f_(f), shown_(std::move(shown)), failure_(failure) {}
  ~CheckedStream() override {
    if (std::fclose(f_) != 0) fail();
  }
  size_t Read(void* buffer, size_t size, size_t count) override { return std::fread(buffer, size, count, f_); }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    const size_t n = std::fwrite(buffer, size, count, f_);
    if (n != count) fail();
    return n;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const int whence = origin == aiOrigin_SET ? SEEK_SET : origin == aiOrigin_CUR ? SEEK_CUR : SEEK_END;
    return std::fseek(f_, long(offset), whence) == 0 ? aiReturn_SUCCESS : aiReturn_FAILURE;
  }
  size_t Tell() const override { return size_t(std::ftell(f_)); }
  size_t FileSize() const override {
    const long at = std::ftell(f_);
    std::fseek(f_, 0, SEEK_END);
    const long size = std::ftell(f_);
    std::fseek(f_, at, SEEK_SET);
    return size_t(size);
  }
  void Flush() override {
    if (std::fflush(f_) != 0) fail();
  }

 private:
  void fail() {
    if (failure_.empty()) failure_ = shown_ + ": " + std::strerror(errno);
  }
  std::FILE* f_;
  std::string shown_;
  std::string& failure_;
};

}  // namespace

Assimp::IOStream* StagingIOSystem::Open(const char* file, const char* mode) {
  const std::string m = mode ? mode : "rb";
  if (m.find('w') == std::string::npos && m.find('a') == std::string::npos) return DefaultIOSystem::Open(file, mode);
  std::FILE* f = std::fopen(out_.temporary_for(file).c_str(), m.c_str());
  if (!f) {
    if (failure_.empty()) failure_ = std::string(file) + ": " + std::strerror(errno);
    return nullptr;
  }
  return new CheckedStream(f, file, failure_);
}

}  // namespace screwmesh::export_
