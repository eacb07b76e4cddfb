#include "xdmf_sidecar.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "dilatant/io/io_error.hpp"
#include "metadata_io.hpp"

namespace dilatant::io::detail {

namespace {

void write_data_item(std::ostream& out, const std::string& source, std::size_t n, std::size_t cols,
                     const char* number_type, int precision) {
  out << "        <DataItem Dimensions=\"" << n;
  if (cols > 1) out << ' ' << cols;
  out << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << source
      << "</DataItem>\n";
}

void write_attribute_block(std::ostream& out, const std::string& prefix, const char* name, const char* kind,
                           std::size_t n, std::size_t cols, const char* number_type, int precision) {
  out << "      <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">\n";
  write_data_item(out, prefix + name, n, cols, number_type, precision);
  out << "      </Attribute>\n";
}

}  // namespace

void write_xdmf_sidecar(const std::string& xdmf_path, const std::string& h5_name,
                        const std::vector<XdmfFrame>& frames) {
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfFrame& f : frames) {
    const std::string prefix = h5_name + ":/" + frames_group_name + "/" + frame_group_name(f.step) + "/";
    out << "    <Grid Name=\"step " << f.step << "\" GridType=\"Uniform\">\n"
        << "      <Time Value=\"" << f.time << "\"/>\n"
        << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.particles
        << "\" NodesPerElement=\"1\"/>\n"
        << "      <Geometry GeometryType=\"XYZ\">\n";
    write_data_item(out, prefix + "position", f.particles, 3, "Float", 8);
    out << "      </Geometry>\n";
    write_attribute_block(out, prefix, "radius", "Scalar", f.particles, 1, "Float", 8);
    write_attribute_block(out, prefix, "velocity", "Vector", f.particles, 3, "Float", 8);
    write_attribute_block(out, prefix, "id", "Scalar", f.particles, 1, "Int", 8);
    write_attribute_block(out, prefix, "group", "Scalar", f.particles, 1, "UChar", 1);
    out << "    </Grid>\n";
  }
  out << "  </Grid>\n  </Domain>\n</Xdmf>\n";

  const std::string temporary = xdmf_path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::trunc);
    file << out.str();
    if (!file) throw IoError(temporary + ": cannot write XDMF sidecar");
  }
  if (std::rename(temporary.c_str(), xdmf_path.c_str()) != 0) {
    throw IoError(xdmf_path + ": cannot replace XDMF sidecar");
  }
}

}  // namespace dilatant::io::detail
