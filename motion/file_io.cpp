#include "motion/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace ms {

namespace {
std::string errnoText(int e) { return std::strerror(e); }

std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// A unique name in the target's folder (rename is atomic only within one file system).
std::string tempBeside(const std::string& target) {
  static std::atomic<unsigned> counter{0};
  return target + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Flushes the folder holding `file`, so the rename itself survives a crash.
void syncFolderOf(const std::string& file) {
  std::string dir = std::filesystem::path(file).parent_path().string();
  if (dir.empty()) dir = ".";
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Renames tmp over target, keeping the replaced file's permissions.
std::optional<Error> commit(const std::string& tmp, const std::string& target, const std::string& shownPath) {
  struct stat st;
  if (::stat(target.c_str(), &st) == 0) ::chmod(tmp.c_str(), st.st_mode & 07777);
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    return Error{shownPath, 0, "", "cannot replace: " + errnoText(e)};
  }
  syncFolderOf(target);
  return std::nullopt;
}
}  // namespace

Expected<std::string> readWholeFile(const std::string& path, long long maxBytes) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error{path, 0, "", std::string("cannot open: ") + std::strerror(errno)};
  struct stat st;
  if (::fstat(::fileno(f), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      std::fclose(f);
      return Error{path, 0, "", "is a folder, not a file"};
    }
    if (S_ISREG(st.st_mode) && st.st_size > maxBytes) {
      std::fclose(f);
      return Error{path, 0, "",
                   "file of " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                       std::to_string(maxBytes) + " (docs/limits.md)"};
    }
  }
  std::string data;
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    if (static_cast<long long>(data.size() + n) > maxBytes) {  // a stream that grows past the limit
      std::fclose(f);
      return Error{path, 0, "", "more than the limit of " + std::to_string(maxBytes) + " bytes (docs/limits.md)"};
    }
    data.append(buf, n);
  }
  bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) return Error{path, 0, "", "read error"};
  return data;
}

Expected<std::string> outputTarget(const std::string& path) {
  if (path.empty()) return Error{path, 0, "", "empty output path"};
  std::string p = path;
  for (int hops = 0;; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return p;  // a new file (its folder is checked when written)
      return Error{path, 0, "", "cannot use as output: " + errnoText(errno)};
    }
    if (S_ISREG(st.st_mode)) return p;
    if (!S_ISLNK(st.st_mode))
      return Error{path, 0, "", "is " + kindOf(st.st_mode) + ", not a regular file: refusing to replace it"};
    if (hops >= 40) return Error{path, 0, "", "too many levels of symbolic links"};
    std::vector<char> buf(size_t(st.st_size > 0 ? st.st_size : 4096) + 1);
    ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) return Error{path, 0, "", "cannot read the symbolic link: " + errnoText(errno)};
    std::filesystem::path link(std::string(buf.data(), size_t(n)));
    p = link.is_absolute() ? link.string() : (std::filesystem::path(p).parent_path() / link).string();
  }
}

std::optional<Error> writeFileAtomicWith(const std::string& path,
                                         const std::function<std::optional<Error>(const std::string& tmp)>& write) {
  auto target = outputTarget(path);
  if (!target) return target.error();
  std::string tmp = tempBeside(*target);
  if (auto e = write(tmp)) {
    ::unlink(tmp.c_str());
    return e;
  }
  int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return Error{path, 0, "", "could not flush to disk"};
  }
  ::close(fd);
  return commit(tmp, *target, path);
}

std::optional<Error> writeFileAtomic(const std::string& path, const std::string& data) {
  auto target = outputTarget(path);
  if (!target) return target.error();
  std::string tmp = tempBeside(*target);
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return Error{path, 0, "", std::string("cannot write: ") + std::strerror(errno)};
  size_t done = 0;
  while (done < data.size()) {
    ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      return Error{path, 0, "", std::string("write failed: ") + std::strerror(e)};
    }
    done += size_t(w);
  }
  if (::fsync(fd) != 0) {
    int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    return Error{path, 0, "", "could not flush to disk: " + errnoText(e)};
  }
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    return Error{path, 0, "", "could not flush to disk"};
  }
  return commit(tmp, *target, path);
}

std::string fileStem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace ms
