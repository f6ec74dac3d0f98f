// io/xdmf.cpp -- see xdmf.hpp.
#include "io/xdmf.hpp"

#include "io/csv.hpp"

#include <fstream>
#include <stdexcept>

namespace adem {

namespace {

std::string xml_escaped(const std::string& s)
{
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

struct Writer {
    std::ostream& out;
    std::string h5;      // escaped file name
    std::string group;   // "/snapshots/<step>"

    // rows x cols of Float/8 or Int/4; cols == 0: a 1-D dataset.
    void data_item(const std::string& indent, const std::string& dataset, std::size_t rows,
                   std::size_t cols, bool integer)
    {
        out << indent << "<DataItem Dimensions=\"" << rows;
        if (cols) out << ' ' << cols;
        out << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\""
            << (integer ? 4 : 8) << "\" Format=\"HDF\">" << h5 << ':' << group << '/' << dataset
            << "</DataItem>\n";
    }

    void attribute(const std::string& name, const std::string& set, const char* center, std::size_t rows,
                   std::size_t cols, bool integer = false)
    {
        const std::string in = "          ";
        out << in << "<Attribute Name=\"" << name << "\" AttributeType=\"" << (cols ? "Vector" : "Scalar")
            << "\" Center=\"" << center << "\">\n";
        data_item(in + "  ", set + "/" + name, rows, cols, integer);
        out << in << "</Attribute>\n";
    }

    void geometry(std::size_t n)
    {
        out << "          <Geometry GeometryType=\"XYZ\">\n";
        data_item("            ", "balls/position", n, 3, false);
        out << "          </Geometry>\n";
    }

    void balls(std::size_t n)
    {
        out << "        <Grid Name=\"balls\" GridType=\"Uniform\">\n"
            << "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
            << "\" NodesPerElement=\"1\">\n";
        data_item("            ", "balls/id", n, 0, true);
        out << "          </Topology>\n";
        geometry(n);
        attribute("radius", "balls", "Node", n, 0);
        attribute("velocity", "balls", "Node", n, 3);
        attribute("spin", "balls", "Node", n, 3);
        attribute("force", "balls", "Node", n, 3);
        attribute("fixed", "balls", "Node", n, 0, true);
        attribute("id", "balls", "Node", n, 0, true);
        out << "        </Grid>\n";
    }

    void bonds(std::size_t n, std::size_t m)
    {
        out << "        <Grid Name=\"bonds\" GridType=\"Uniform\">\n"
            << "          <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m
            << "\" NodesPerElement=\"2\">\n";
        data_item("            ", "bonds/pair", m, 2, true);
        out << "          </Topology>\n";
        geometry(n);
        attribute("force_n", "bonds", "Cell", m, 0);
        attribute("force_s", "bonds", "Cell", m, 3);
        attribute("moment_n", "bonds", "Cell", m, 0);
        attribute("moment_s", "bonds", "Cell", m, 3);
        attribute("sigma_max", "bonds", "Cell", m, 0);
        attribute("tau_max", "bonds", "Cell", m, 0);
        out << "        </Grid>\n";
    }
};

}  // namespace

void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const std::vector<XdmfSnapshot>& snapshots)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing");
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
        << "  <Domain>\n"
        << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    Writer w{out, xml_escaped(h5_name), {}};
    for (const XdmfSnapshot& s : snapshots) {
        w.group = "/snapshots/" + std::to_string(s.step);
        out << "      <Grid Name=\"step " << s.step << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
            << "        <Time Value=\"" << full_precision(s.time) << "\"/>\n";
        if (s.balls > 0) {
            w.balls(s.balls);
            if (s.bonds > 0) w.bonds(s.balls, s.bonds);
        }
        out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace adem
