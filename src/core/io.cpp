#include "selfmodel/core/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "selfmodel/core/error.hpp"

namespace selfmodel {
namespace fs = std::filesystem;

namespace {

fs::path temp_path_for(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.parent_path() /
         ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
          std::to_string(counter.fetch_add(1)));
}

void fsync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return;  // best effort for directories on filesystems that refuse it
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_atomic(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  if (path.empty() || path.filename().empty())
    throw IoError("write_atomic: expected a file path, got '" + path.string() + "'");
  std::error_code ec;
  if (!path.parent_path().empty()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec)
      throw IoError("cannot create directory '" + path.parent_path().string() +
                    "': " + ec.message());
  }
  const fs::path tmp = temp_path_for(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out)
        throw IoError("cannot open '" + tmp.string() + "' for writing: " + std::strerror(errno));
      writer(out);
      out.flush();
      if (!out) throw IoError("write to '" + tmp.string() + "' failed (disk full?)");
    }
    fsync_path(tmp, false);
    fs::rename(tmp, path, ec);
    if (ec)
      throw IoError("cannot rename '" + tmp.string() + "' to '" + path.string() +
                    "': " + ec.message());
    fsync_path(path.parent_path().empty() ? fs::path(".") : path.parent_path(), true);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void write_atomic(const fs::path& path, std::string_view bytes) {
  write_atomic(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path.string() + "' for reading: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("read of '" + path.string() + "' failed");
  return ss.str();
}

}  // namespace selfmodel
