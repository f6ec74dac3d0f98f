// io/output_files.cpp -- see output_files.hpp.
#include "io/output_files.hpp"

#include "core/check.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace adem {

namespace fs = std::filesystem;

fs::path output_file(const fs::path& dir, const std::string& name, const std::string& what)
{
    const bool one_component = !name.empty() && name != "." && name != ".."
                               && name.find('/') == std::string::npos && name.find('\0') == std::string::npos;
    if (!one_component)
        throw InputError(dir.string(), {{what, "\"" + name + "\"",
                                         "must be one file name inside the output directory (not empty, . or .., "
                                         "no /)"}});
    return dir / name;
}

fs::path partial_path(const fs::path& final_path)
{
    fs::path p = final_path;
    p += ".partial-" + std::to_string(::getpid());
    return p;
}

// ---- The lock ------------------------------------------------------------------------

namespace {

std::string holder_of(int fd)
{
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid.empty() ? "another run" : "process " + pid;
}

}  // namespace

OutputLock::OutputLock(const fs::path& dir, const std::string& stem)
{
    path_ = output_file(dir, stem, "output.stem");
    path_ += ".lock";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create output directory " + dir.string() + ": " + ec.message());
    for (;;) {   // a lock file removed by its holder between our open and flock is retried
        fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0) throw std::runtime_error("cannot open lock file " + path_.string() + ": " + std::strerror(errno));
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            const std::string who = holder_of(fd_);
            ::close(fd_);
            fd_ = -1;
            if (err == EWOULDBLOCK)
                throw InputError(path_.string(), {{"(lock)", "held by " + who,
                                                   "one run at a time per output directory and stem: wait for it, "
                                                   "or give another -o or output.stem"}});
            throw std::runtime_error("cannot lock " + path_.string() + ": " + std::strerror(err));
        }
        struct stat held {}, named {};
        if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino
            && held.st_dev == named.st_dev)
            break;
        ::close(fd_);
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
        throw std::runtime_error("cannot write lock file " + path_.string() + ": " + std::strerror(errno));
    run_files::holding(path_);
}

OutputLock::~OutputLock()
{
    run_files::done(path_);
    ::unlink(path_.c_str());   // while still held: a waiting run then sees another inode and retries
    ::close(fd_);
}

// ---- What a signal leaves ---------------------------------------------------------------

namespace run_files {
namespace {

struct Entry {
    std::string partial, final_path;   // final_path empty: no final file of this name
    bool lock = false;
};

std::mutex registry_mutex;             // threads of one run
std::vector<Entry> entries;
std::string checkpoint_line;           // "checkpoint F (after step K)"
std::atomic<int> busy{0};              // the registry is being changed: a signal waits for it
std::atomic<int> pending{0};           // a signal that arrived while busy

void put(const char* s)
{
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, s, std::strlen(s));   // nothing to do if stderr is gone
}

[[noreturn]] void leave(int sig)
{
    put("\ninterrupted by ");
    put(sig == SIGINT ? "SIGINT" : "SIGTERM");
    put(":");
    bool any = false;
    for (const Entry& e : entries)
        if (!e.lock && ::unlink(e.partial.c_str()) == 0) {
            put(any ? ", " : " removed the partial files ");
            put(e.partial.c_str());
            any = true;
        }
    if (!any) put(" no partial file to remove");
    any = false;
    struct stat st {};
    for (const Entry& e : entries)
        if (!e.final_path.empty() && ::stat(e.final_path.c_str(), &st) == 0) {
            put(any ? ", " : "; earlier complete results kept: ");
            put(e.final_path.c_str());
            any = true;
        }
    if (!checkpoint_line.empty()) {
        put("; ");
        put(checkpoint_line.c_str());
    } else {
        put("; no checkpoint");
    }
    put("\n");
    for (const Entry& e : entries)
        if (e.lock) ::unlink(e.partial.c_str());
    ::_exit(128 + sig);
}

void on_signal(int sig)
{
    if (busy.load()) {
        pending.store(sig);
        return;
    }
    leave(sig);
}

template <class F>
void change(F&& f)
{
    const std::lock_guard<std::mutex> guard(registry_mutex);
    busy.store(1);
    f();
    busy.store(0);
    if (const int sig = pending.exchange(0)) leave(sig);
}

}  // namespace

void writing(const fs::path& partial, const fs::path& final_path)
{
    change([&] { entries.push_back({partial.string(), final_path.string(), false}); });
}

void holding(const fs::path& lock)
{
    change([&] { entries.push_back({lock.string(), {}, true}); });
}

void done(const fs::path& partial)
{
    change([&] { std::erase_if(entries, [&](const Entry& e) { return e.partial == partial.string(); }); });
}

void checkpoint(const fs::path& file, std::int64_t step)
{
    change([&] { checkpoint_line = "checkpoint kept: " + file.string() + " (after step " + std::to_string(step)
                                   + "; continue with --restart)"; });
}

void handle_interrupts()
{
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace run_files

// ---- Checksum ------------------------------------------------------------------------

void Fnv1a64::add(const void* data, std::size_t bytes)
{
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
}

std::string Fnv1a64::hex() const
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
}

}  // namespace adem
