// io/output_files.hpp -- where a run may write, and what it leaves when it stops.
//
// Every file of a run is DIR/NAME.ext, NAME one path component (output_file). It is
// written as NAME.ext.partial-PID (one per process, so two runs never share a partial) and
// renamed over NAME.ext when complete; an earlier complete NAME.ext stays until that rename.
// A run holds DIR/STEM.lock (flock, exclusive) while it writes files of STEM: a second run
// into the same directory and stem is refused naming the lock file. The kernel releases a
// flock when its process dies, so a lock file left by a killed run (kill -9) is stale and
// the next run takes it over; a run that ends removes its lock file.
// SIGINT and SIGTERM remove the partial files of the run, print one line saying what is
// left (complete files, partials removed, the checkpoint) and exit 128 + the signal number.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

namespace adem {

// dir / name, when name is one path component (not empty, ".", ".." or with a '/'):
// else InputError naming the field `what` (e.g. "output.stem") and the value.
std::filesystem::path output_file(const std::filesystem::path& dir, const std::string& name,
                                  const std::string& what);

// final + ".partial-PID" of this process.
std::filesystem::path partial_path(const std::filesystem::path& final_path);

// The exclusive lock of DIR/STEM.lock; InputError naming the lock file (and the process
// id written in it) when another run holds it.
class OutputLock {
public:
    OutputLock(const std::filesystem::path& dir, const std::string& stem);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

// The files of the run in this process, for the line printed on SIGINT / SIGTERM.
namespace run_files {
// A partial file being written: removed on a signal. `final_path` is reported as kept
// when it exists (an earlier complete result).
void writing(const std::filesystem::path& partial, const std::filesystem::path& final_path);
// A lock file this run holds: removed on a signal.
void holding(const std::filesystem::path& lock);
// The partial (or lock) was renamed or removed.
void done(const std::filesystem::path& partial);
// A checkpoint this run saved (reported on a signal with its step).
void checkpoint(const std::filesystem::path& file, std::int64_t step);
// SIGINT and SIGTERM handlers (app/main.cpp calls this once).
void handle_interrupts();
}  // namespace run_files

// FNV-1a, 64 bit: a change of any single byte always changes the value (each step is a
// bijection of the state), which is what a checksum of a saved file must guarantee.
class Fnv1a64 {
public:
    void add(const void* data, std::size_t bytes);
    std::uint64_t value() const { return h_; }
    std::string hex() const;

private:
    std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace adem
