#include "sim/io/xdmf_writer.hpp"

#include <fmt/format.h>

#include "sim/io/durable_file.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {
namespace {

// Field names and file names end up in XML attributes and text: escape the five specials.
std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* attribute_type(int components) {
  switch (components) {
    case 1:
      return "Scalar";
    case 3:
      return "Vector";
    case 6:
      return "Tensor6";
    case 9:
      return "Tensor";
    default:
      return "Matrix";
  }
}

std::string dimensions(std::size_t n, int components) {
  return components == 1 ? fmt::format("{}", n) : fmt::format("{} {}", n, components);
}

std::string data_item(const std::string& h5, const std::string& dataset, std::size_t n, int components,
                      const char* number_type) {
  return fmt::format(
      "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"8\" "
      "Format=\"HDF\">{}:{}</DataItem>\n",
      dimensions(n, components), number_type, h5, xml_escape(dataset));
}

}  // namespace

std::string xdmf_grid_text(const XdmfFrame& f) {
  const std::string h5 = xml_escape(f.file);
  std::string out;
  const std::size_t n = f.particles;
  out += fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", xml_escape(f.name));
  out += fmt::format("        <Time Value=\"{}\"/>\n", f.time);
  // One vertex cell per particle: ParaView then treats particles as both points and cells.
  out += fmt::format(
      "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", n);
  out += "        <Geometry GeometryType=\"XYZ\">\n";
  out += data_item(h5, f.group + "/position", n, 3, "Float");
  out += "        </Geometry>\n";
  out += "        <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n";
  out += data_item(h5, f.group + "/id", n, 1, "Int");
  out += "        </Attribute>\n";
  for (const XdmfField& field : f.fields) {
    if (field.name == "position") continue;  // already the geometry
    out += fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n",
                       xml_escape(field.name), attribute_type(field.components));
    out += data_item(h5, f.group + "/" + field.name, n, field.components, "Float");
    out += "        </Attribute>\n";
  }
  out += "      </Grid>\n";
  return out;
}

std::string xdmf_document(const std::string& grids) {
  return "<?xml version=\"1.0\" ?>\n"
         "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"2.0\">\n"
         "  <Domain>\n"
         "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
         grids +
         "    </Grid>\n"
         "  </Domain>\n"
         "</Xdmf>\n";
}

void write_xdmf_document(const std::filesystem::path& xdmf_path, const std::string& document) {
  write_text_durably(xdmf_path, document);
}

}  // namespace sim::io
