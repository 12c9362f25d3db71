#include "keypose/io/atomic_file.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace keypose {

namespace {

// Temporary files in flight, kept in fixed storage so a signal handler can remove them
// without allocating or locking.
constexpr std::size_t slot_count = 64;
constexpr std::size_t path_capacity = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a path
  char path[path_capacity] = {};
};
// Constant-initialised (zeros in .bss): no start-up code writes its 64 pages.
constinit std::array<Slot, slot_count> slots{};

// A file being created is not in a slot yet. So that an interrupt on one thread cannot miss
// a file another thread is creating, creation happens with signals blocked on its thread and
// is counted; the cleanup first closes the door (dying), then waits for creations in flight.
std::atomic<bool> dying{false};
std::atomic<int> creating{0};

int claim_slot(const std::string& path) {
  if (path.size() + 1 > path_capacity) return -1;
  for (std::size_t i = 0; i < slot_count; ++i) {
    int expected = 0;
    if (slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].state.store(2);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void release_slot(int slot) {
  if (slot >= 0) slots[static_cast<std::size_t>(slot)].state.store(0);
}

Error io_error(const std::string& path, const std::string& what) {
  return make_error(ErrorKind::io, SourceLocation{path, 0, 0}, what + ": " + std::strerror(errno),
                    "check that the folder exists, is writable and has free space");
}

}  // namespace

void remove_temporary_files_now() {
  dying.store(true);
  while (creating.load() != 0) {
    // Another thread is between creating its temporary file and recording it; it cannot be
    // this thread, which has signals blocked while it does that.
  }
  for (Slot& slot : slots) {
    if (slot.state.load() == 2) ::unlink(slot.path);
  }
}

Result<AtomicFileWriter> AtomicFileWriter::create(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  std::string temp = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  sigset_t all, previous;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &previous);
  creating.fetch_add(1);
  int fd = -1, slot = -1;
  if (!dying.load()) {
    fd = ::mkstemp(temp.data());
    if (fd >= 0) slot = claim_slot(temp);
  }
  creating.fetch_sub(1);
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (fd < 0) {
    if (dying.load()) errno = EINTR;
    return io_error(path, "cannot create a temporary file next to the output");
  }
  ::fchmod(fd, 0644);
  return AtomicFileWriter(path, std::move(temp), fd, slot);
}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : path_(std::move(other.path_)),
      temp_(std::exchange(other.temp_, {})),
      fd_(std::exchange(other.fd_, -1)),
      slot_(std::exchange(other.slot_, -1)) {}

AtomicFileWriter::~AtomicFileWriter() { discard(); }

void AtomicFileWriter::discard() {
  if (temp_.empty()) return;  // moved from, or committed
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temp_.c_str());
  release_slot(slot_);
  fd_ = -1;
  slot_ = -1;
  temp_.clear();
}

Status AtomicFileWriter::append(std::string_view data) {
  const char* next = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t wrote = ::write(fd_, next, left);
    if (wrote < 0) {
      if (errno == EINTR) continue;
      Error e = io_error(path_, "cannot write the output");
      discard();
      return e;
    }
    next += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
  return {};
}

Status AtomicFileWriter::commit(Durability durability) {
  const char* failure = nullptr;
  if (durability == Durability::flushed && ::fsync(fd_) != 0) {
    failure = "cannot flush the output to disk";
  } else if (::close(std::exchange(fd_, -1)) != 0) {
    failure = "cannot close the output";
  } else if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    failure = "cannot move the output into place";
  }
  if (failure) {
    Error e = io_error(path_, failure);  // before discard() changes errno
    discard();
    return e;
  }
  release_slot(std::exchange(slot_, -1));
  temp_.clear();
  return {};
}

Status write_file_atomically(const std::string& path, std::string_view content, Durability durability) {
  Result<AtomicFileWriter> writer = AtomicFileWriter::create(path);
  if (!writer) return std::move(writer).error();
  if (Status st = writer->append(content); !st) return st;
  return writer->commit(durability);
}

Status create_folder(const std::string& path, std::string_view what) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path)) {
    return make_error(ErrorKind::io, SourceLocation{path, 0, 0},
                      "cannot create " + std::string(what) + (ec ? ": " + ec.message() : std::string()));
  }
  return {};
}

Status flush_file_system(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return io_error(path, "cannot open the output folder to flush it");
  const int result = ::syncfs(fd);
  ::close(fd);
  if (result != 0) return io_error(path, "cannot flush the outputs to disk");
  return {};
}

}  // namespace keypose
