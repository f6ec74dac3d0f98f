// io/text_file.cpp -- see text_file.hpp.
#include "io/text_file.hpp"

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
    const std::filesystem::path partial = path.string() + ".partial";
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + partial.string());
        out << text;
        out.close();
        if (!out) throw std::runtime_error("cannot write " + partial.string());
    }
    std::filesystem::rename(partial, path);
}

}  // namespace adem
