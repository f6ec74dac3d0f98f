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

    // rows x cols of Float/8, Int/4, Int/8 or UChar/1 under `group`; cols == 0: a 1-D dataset.
    void data_item(const std::string& indent, const std::string& dataset, std::size_t rows, std::size_t cols,
                   const char* type = "Float", int precision = 8)
    {
        out << indent << "<DataItem Dimensions=\"" << rows;
        if (cols) out << ' ' << cols;
        out << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5 << ':'
            << group << '/' << dataset << "</DataItem>\n";
    }

    void attribute(const std::string& name, const std::string& dataset, const char* center, std::size_t rows,
                   std::size_t cols, const char* type = "Float", int precision = 8)
    {
        const std::string in = "          ";
        out << in << "<Attribute Name=\"" << name << "\" AttributeType=\"" << (cols ? "Vector" : "Scalar")
            << "\" Center=\"" << center << "\">\n";
        data_item(in + "  ", dataset, rows, cols, type, precision);
        out << in << "</Attribute>\n";
    }

    void geometry(const std::string& dataset, std::size_t n)
    {
        out << "          <Geometry GeometryType=\"XYZ\">\n";
        data_item("            ", dataset, n, 3);
        out << "          </Geometry>\n";
    }

    void topology(const char* type, std::size_t elements, int per, const std::string& dataset, std::size_t cols)
    {
        out << "          <Topology TopologyType=\"" << type << "\" NumberOfElements=\"" << elements
            << "\" NodesPerElement=\"" << per << "\">\n";
        data_item("            ", dataset, elements, cols, "Int", 4);
        out << "          </Topology>\n";
    }

    void balls(std::size_t n)
    {
        out << "        <Grid Name=\"balls\" GridType=\"Uniform\">\n";
        topology("Polyvertex", n, 1, "balls/id", 0);
        geometry("balls/position", n);
        attribute("radius", "balls/radius", "Node", n, 0);
        attribute("velocity", "balls/velocity", "Node", n, 3);
        attribute("spin", "balls/spin", "Node", n, 3);
        attribute("force", "balls/force", "Node", n, 3);
        attribute("fixed", "balls/fixed", "Node", n, 0, "Int", 4);
        attribute("id", "balls/id", "Node", n, 0, "Int", 4);
        out << "        </Grid>\n";
    }

    void bonds(std::size_t n, std::size_t m)
    {
        out << "        <Grid Name=\"bonds\" GridType=\"Uniform\">\n";
        topology("Polyline", m, 2, "bonds/pair", 2);
        geometry("balls/position", n);
        for (const char* a : {"force_n", "moment_n", "sigma_max", "tau_max"})
            attribute(a, std::string("bonds/") + a, "Cell", m, 0);
        for (const char* a : {"force_s", "moment_s"}) attribute(a, std::string("bonds/") + a, "Cell", m, 3);
        out << "        </Grid>\n";
    }

    void contacts(std::size_t n, std::size_t c)
    {
        out << "        <Grid Name=\"contacts\" GridType=\"Uniform\">\n";
        topology("Polyline", c, 2, "contacts/pair", 2);
        geometry("balls/position", n);
        attribute("force_n", "contacts/force_n", "Cell", c, 0);
        attribute("force_s", "contacts/force_s", "Cell", c, 3);
        out << "        </Grid>\n";
    }

    void walls(std::size_t p, std::size_t q)
    {
        out << "        <Grid Name=\"walls\" GridType=\"Uniform\">\n";
        topology("Quadrilateral", q, 4, "walls/quads", 4);
        geometry("walls/vertices", p);
        attribute("wall", "walls/quad_wall", "Cell", q, 0, "Int", 4);
        attribute("force", "walls/quad_force", "Cell", q, 3);
        attribute("velocity", "walls/quad_velocity", "Cell", q, 3);
        out << "        </Grid>\n";
    }

    void broken(std::size_t k)
    {
        out << "        <Grid Name=\"broken\" GridType=\"Uniform\">\n";
        topology("Polyvertex", k, 1, "broken/id", 0);
        geometry("broken/point", k);
        attribute("mode", "broken/mode", "Node", k, 0, "UChar", 1);
        attribute("step", "broken/step", "Node", k, 0, "Int", 8);
        for (const char* a : {"time", "sigma_max", "tau_max"}) attribute(a, std::string("broken/") + a, "Node", k, 0);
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
            if (s.contacts > 0) w.contacts(s.balls, s.contacts);
        }
        if (s.wall_quads > 0) w.walls(s.wall_vertices, s.wall_quads);
        if (s.breakages > 0) w.broken(s.breakages);
        out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace adem
