#include "tes3/collada_text.h"

#include <algorithm>
#include <iterator>

namespace lx::tes3 {

namespace {

// Elements whose text Assimp 5.2.5 reads with a number or token parser that
// does not skip leading whitespace (issues 4951, 5591), plus their siblings
// of the same kinds so that no such element is missed: numbers and lists of
// numbers, names and IDREFs (xs:list), URIs (xs:anyURI) and the up axis
// (an enumeration). Whitespace at either end of these is not data.
constexpr std::string_view kTrimmed[] = {
    "float", "int", "bool", "color", "param",  // param: a sampler's source, an xs:NCName
    "float_array", "int_array", "bool_array", "Name_array", "IDREF_array", "SIDREF_array",
    "p", "v", "vcount", "h", "matrix", "bind_shape_matrix", "translate", "rotate", "scale", "skew", "lookat",
    "init_from", "source", "up_axis", "constant_attenuation", "linear_attenuation", "quadratic_attenuation",
    "falloff_angle", "falloff_exponent", "xfov", "yfov", "xmag", "ymag", "aspect_ratio", "znear", "zfar"};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// The index of the '>' that ends the tag whose name starts at `i`, past
// quoted attribute values (which may hold '>'); npos when the text ends first.
size_t tag_end(std::string_view s, size_t i) {
  char quote = 0;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i;
    }
  }
  return std::string_view::npos;
}

// The value of attribute `want` in a start tag's text (after its name).
std::string attribute(std::string_view attrs, std::string_view want) {
  size_t i = 0;
  while (i < attrs.size()) {
    while (i < attrs.size() && (is_space(attrs[i]) || attrs[i] == '/')) ++i;
    size_t name_start = i;
    while (i < attrs.size() && !is_space(attrs[i]) && attrs[i] != '=' && attrs[i] != '/') ++i;
    std::string_view name = attrs.substr(name_start, i - name_start);
    while (i < attrs.size() && is_space(attrs[i])) ++i;
    if (i >= attrs.size() || attrs[i] != '=') continue;
    ++i;
    while (i < attrs.size() && is_space(attrs[i])) ++i;
    if (i >= attrs.size() || (attrs[i] != '"' && attrs[i] != '\'')) return {};
    char quote = attrs[i++];
    size_t end = attrs.find(quote, i);
    if (end == std::string_view::npos) return {};
    if (name == want) return std::string(attrs.substr(i, end - i));
    i = end + 1;
  }
  return {};
}

// Copies a construct that is not an element (comment, CDATA, processing
// instruction, declaration) starting at `lt`; returns where copying stopped.
size_t copy_special(std::string_view xml, size_t lt, std::string& out) {
  struct Kind {
    std::string_view open, close;
  };
  for (Kind k : {Kind{"<!--", "-->"}, Kind{"<![CDATA[", "]]>"}, Kind{"<?", "?>"}, Kind{"<!", ">"}}) {
    if (xml.substr(lt, k.open.size()) != k.open) continue;
    size_t end = xml.find(k.close, lt + k.open.size());
    end = end == std::string_view::npos ? xml.size() : end + k.close.size();
    out.append(xml.substr(lt, end - lt));
    return end;
  }
  return std::string_view::npos;
}

}  // namespace

PreparedCollada prepare_collada(std::string_view xml) {
  PreparedCollada out;
  out.text.reserve(xml.size());
  int depth = 0;          // open elements; the root <COLLADA> is depth 1 once open
  bool in_asset = false;  // inside the root's own <asset> (the only one Assimp and OSG read)
  size_t i = 0;
  while (i < xml.size()) {
    size_t lt = xml.find('<', i);
    if (lt == std::string_view::npos) lt = xml.size();
    out.text.append(xml.substr(i, lt - i));
    if (lt == xml.size()) break;
    if (size_t next = copy_special(xml, lt, out.text); next != std::string_view::npos) {
      i = next;
      continue;
    }
    size_t gt = tag_end(xml, lt + 1);
    if (gt == std::string_view::npos) {  // cut short: leave the rest to Assimp's error
      out.text.append(xml.substr(lt));
      break;
    }
    bool closing = xml[lt + 1] == '/';
    size_t name_start = lt + (closing ? 2 : 1), name_end = name_start;
    while (name_end < gt && !is_space(xml[name_end]) && xml[name_end] != '/') ++name_end;
    std::string_view name = xml.substr(name_start, name_end - name_start);
    if (size_t colon = name.rfind(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
    bool self_closing = !closing && xml[gt - 1] == '/';
    i = gt + 1;

    if (closing) {
      if (in_asset && depth == 2 && name == "asset") in_asset = false;
      depth = std::max(0, depth - 1);
      out.text.append(xml.substr(lt, i - lt));
      continue;
    }
    if (name == "asset" && depth == 1 && !self_closing) in_asset = true;
    if (in_asset && depth == 2 && name == "unit") {
      // Left out of the copy (the value is kept for messages and tests).
      out.unit_meter = attribute(xml.substr(name_end, gt - name_end), "meter");
      if (!self_closing) {
        size_t close = xml.find("</", i);
        size_t close_gt = close == std::string_view::npos ? close : tag_end(xml, close + 2);
        i = close_gt == std::string_view::npos ? xml.size() : close_gt + 1;
      }
      continue;
    }
    out.text.append(xml.substr(lt, i - lt));
    if (self_closing) continue;
    ++depth;
    if (std::find(std::begin(kTrimmed), std::end(kTrimmed), name) == std::end(kTrimmed)) continue;
    size_t next = xml.find('<', i);
    if (next == std::string_view::npos) next = xml.size();
    std::string_view text = trim(xml.substr(i, next - i));
    if (in_asset && depth == 3 && name == "up_axis")
      out.up = text == "Z_UP" ? ColladaUpAxis::Z : text == "X_UP" ? ColladaUpAxis::X : ColladaUpAxis::Y;
    out.text.append(text);
    i = next;
  }
  return out;
}

}  // namespace lx::tes3
