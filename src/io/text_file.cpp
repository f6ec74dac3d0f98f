// io/text_file.cpp -- see text_file.hpp.
#include "io/text_file.hpp"

#include "io/output_files.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace adem {

bool read_file_text(const std::filesystem::path& path, std::string& text)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    return true;
}

std::string read_input_file(const std::filesystem::path& path)
{
    std::string text;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path.string(), {{"(file)", "", "is a directory: give a scene file"}});
    if (!read_file_text(path, text)) throw InputError(path.string(), {{"(file)", "", "cannot be opened for reading"}});
    return text;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text)
{
    const std::filesystem::path partial = partial_path(path);
    run_files::writing(partial, path);
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    std::error_code ec;
    if (out) std::filesystem::rename(partial, path, ec);
    if (!out || ec) std::filesystem::remove(partial);
    run_files::done(partial);
    if (!out || ec) throw std::runtime_error("cannot write " + path.string() + (ec ? ": " + ec.message() : ""));
}

}  // namespace adem
