// io/text_file.hpp -- whole text files: read at once, written so that a crash never leaves
// a file that looks complete (NAME.partial-PID, renamed over NAME when written).
#pragma once
#include "core/check.hpp"

#include <filesystem>
#include <string>

namespace adem {

// The whole file as text: false when it cannot be read.
bool read_file_text(const std::filesystem::path& path, std::string& text);
// The same, or InputError naming the file.
std::string read_input_file(const std::filesystem::path& path);

// Writes `text` to path.partial-PID and renames it over path; std::runtime_error naming the
// file when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace adem
