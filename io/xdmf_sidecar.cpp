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
  out << "          <DataItem Dimensions=\"" << n;
  if (cols > 1) out << ' ' << cols;
  out << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << source
      << "</DataItem>\n";
}

void write_attribute_block(std::ostream& out, const std::string& source, const char* name, const char* kind,
                           const char* center, std::size_t n, std::size_t cols, const char* number_type,
                           int precision) {
  out << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"" << center
      << "\">\n";
  write_data_item(out, source, n, cols, number_type, precision);
  out << "        </Attribute>\n";
}

void write_geometry(std::ostream& out, const std::string& prefix, std::size_t n) {
  out << "        <Geometry GeometryType=\"XYZ\">\n";
  write_data_item(out, prefix + "position", n, 3, "Float", 8);
  out << "        </Geometry>\n";
}

// The particles: with point_rows, one Polyvertex cell per particle (ParaView's Xdmf3
// reader makes no cells from a Polyvertex without connectivity, so the Surface and
// Points representations would show nothing); without, the old point cloud.
void write_particle_grid(std::ostream& out, const std::string& prefix, const XdmfFrame& f) {
  const std::size_t n = f.particles;
  out << "      <Grid Name=\"particles\" GridType=\"Uniform\">\n";
  if (f.viewer_datasets) {
    out << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n";
    write_data_item(out, prefix + "point_rows", n, 1, "Int", 8);
    out << "        </Topology>\n";
  } else {
    out << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n";
  }
  write_geometry(out, prefix, n);
  write_attribute_block(out, prefix + "radius", "radius", "Scalar", "Node", n, 1, "Float", 8);
  write_attribute_block(out, prefix + "velocity", "velocity", "Vector", "Node", n, 3, "Float", 8);
  write_attribute_block(out, prefix + "angular_velocity", "angular_velocity", "Vector", "Node", n, 3, "Float", 8);
  write_attribute_block(out, prefix + "mass", "mass", "Scalar", "Node", n, 1, "Float", 8);
  write_attribute_block(out, prefix + "id", "id", "Scalar", "Node", n, 1, "Int", 8);
  write_attribute_block(out, prefix + "group", "group", "Scalar", "Node", n, 1, "UChar", 1);
  out << "      </Grid>\n";
}

// The pair contacts (frames with the viewer datasets): one line between the two centres each (points of the particles'
// geometry), with the contact's force and its normal part, so force chains show.
void write_contact_grid(std::ostream& out, const std::string& prefix, const XdmfFrame& f) {
  const std::size_t m = f.contacts;
  out << "      <Grid Name=\"contacts\" GridType=\"Uniform\">\n"
      << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m << "\" NodesPerElement=\"2\">\n";
  write_data_item(out, prefix + "contact_rows", m, 2, "Int", 8);
  out << "        </Topology>\n";
  write_geometry(out, prefix, f.particles);
  write_attribute_block(out, prefix + "contact_normal_force", "normal_force", "Scalar", "Cell", m, 1, "Float", 8);
  write_attribute_block(out, prefix + "contact_force", "force", "Vector", "Cell", m, 3, "Float", 8);
  out << "      </Grid>\n";
}

}  // namespace

void write_xdmf_sidecar(const std::string& xdmf_path, const std::string& h5_name,
                        const std::vector<XdmfFrame>& frames) {
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "  <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfFrame& f : frames) {
    const std::string prefix = h5_name + ":/" + frames_group_name + "/" + frame_group_name(f.step) + "/";
    out << "    <Grid Name=\"step " << f.step << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "      <Time Value=\"" << f.time << "\"/>\n";
    write_particle_grid(out, prefix, f);
    // Also when empty (0 lines): every frame then has the same two blocks, which keeps
    // ParaView's colouring and block selection the same over time.
    if (f.viewer_datasets) write_contact_grid(out, prefix, f);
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
