// Linked with -DADEM_SANITIZE=ON into every program of the project (the CLI, each test
// program, the benchmarks): LeakSanitizer's default suppressions, so that a sanitized
// `ctest` needs no environment variable.
//
// One entry, for a leak inside Debian 12's HDF5 1.10.8 itself: handed a file whose metadata
// is damaged, the library fails part way through opening an object and keeps 56 bytes it
// allocated (CheckpointTrust.FlippedByteAnywhereIsRefused flips bytes of the superblock and
// object headers on purpose, and the checkpoint reader opens a damaged file to name the
// dataset that was edited). The suppression hides nothing of this project's own: every HDF5
// handle it opens is an h5::Id closed by its destructor, and a handle left open would not be
// reported anyway, since HDF5 closes every open handle at exit, before the leak check runs.
#if defined(__SANITIZE_ADDRESS__)   // empty in any other build
extern "C" const char* __lsan_default_suppressions()
{
    return "leak:libhdf5_serial.so\n";
}
#endif
