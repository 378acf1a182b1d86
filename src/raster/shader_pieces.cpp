// Each piece mirrors a step of scene/lighting.h or of the shading pipeline
// (FORMATS.md 3.4); keep them in step with the C++ when either changes.
#include "raster/shader_pieces.h"

#include <string>

#include "raster/options.h"

namespace lx::raster::pieces {

namespace {
std::string uv_name(int set) { return "v_uv" + std::to_string(set); }
}  // namespace

void common(ShaderComposer& c, bool orthographic) {
  // invariant: every program puts a vertex at the same depth, so that
  // coplanar layers (terrain) pass the LEQUAL test over their base.
  c.vs_decl(R"(invariant gl_Position;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
)");
  c.vs_main(R"(  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_proj * world;
)");
  c.fs_decl(R"(in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec3 u_view_forward;
uniform vec3 u_mat_ambient;
uniform vec3 u_mat_diffuse;
uniform vec3 u_mat_emissive;
uniform float u_mat_alpha;
struct Surface { vec3 ambient; vec3 diffuse; vec3 emissive; float alpha; };
)");
  // The eye ray through the fragment: from the eye, or for an orthographic
  // camera from the fragment's foot on the image plane.
  c.fs_main(Stage::Setup, R"(  Surface s = Surface(u_mat_ambient, u_mat_diffuse, u_mat_emissive, u_mat_alpha);
  vec3 p = v_world;
  vec3 n = normalize(v_normal);
)");
  c.fs_main(Stage::Setup, orthographic ? "  vec3 ray_origin = p - u_view_forward * dot(p - u_eye, u_view_forward);\n"
                                       : "  vec3 ray_origin = u_eye;\n");
  c.fs_main(Stage::Setup, R"(  float frag_dist = length(p - ray_origin);
  vec3 view_dir = (p - ray_origin) / max(frag_dist, 1e-6);
  vec4 c = vec4(1.0);
)");
  // The diffuse alpha (material, or material x vertex) scales the base alpha.
  c.fs_main(Stage::SurfaceAlpha, "  c.a *= s.alpha;\n");
}

void uv_set(ShaderComposer& c, int set) {
  std::string n = std::to_string(set);
  c.vs_decl("layout(location = " + std::to_string(3 + set) + ") in vec2 a_uv" + n + ";\nout vec2 v_uv" + n + ";\n");
  c.vs_main("  v_uv" + n + " = a_uv" + n + ";\n");
  c.fs_decl("in vec2 v_uv" + n + ";\n");
}

void texture(ShaderComposer& c, ShaderSlot slot, int uv) {
  std::string sampler = std::string("u_tex_") + slot_name(slot);
  std::string fetch = "texture(" + sampler + ", " + uv_name(uv) + ")";
  c.fs_decl("uniform sampler2D " + sampler + ";\n");
  switch (slot) {
    case ShaderSlot::Base: c.fs_main(Stage::Base, "  c = " + fetch + ";\n"); break;
    case ShaderSlot::Dark: c.fs_main(Stage::Dark, "  c *= " + fetch + ";\n"); break;
    case ShaderSlot::Detail: c.fs_main(Stage::Detail, "  c.rgb *= " + fetch + ".rgb * 2.0;\n"); break;
    case ShaderSlot::Glow: c.fs_main(Stage::GlowMap, "  c.rgb += " + fetch + ".rgb;\n"); break;
    default:  // decals, in slot order
      c.fs_main(Stage::Decal, "  { vec4 decal = " + fetch + "; c.rgb = mix(c.rgb, decal.rgb, decal.a); }\n");
      break;
  }
}

void vertex_colors(ShaderComposer& c, VertexColors mode) {
  if (mode == VertexColors::None) return;
  c.vs_decl("layout(location = 2) in vec4 a_color;\nout vec4 v_color;\n");
  c.vs_main("  v_color = a_color;\n");
  c.fs_decl("in vec4 v_color;\n");
  if (mode == VertexColors::Emissive)
    c.fs_main(Stage::Setup, "  s.emissive = v_color.rgb;\n");
  else
    c.fs_main(Stage::Setup, "  s.ambient = v_color.rgb;\n  s.diffuse = v_color.rgb;\n  s.alpha *= v_color.a;\n");
}

void unlit(ShaderComposer& c) { c.fs_main(Stage::Setup, "  s.ambient = vec3(0.0);\n  s.diffuse = vec3(0.0);\n"); }

void alpha_test(ShaderComposer& c, scene::CompareFunc func) {
  // Compared on the 0..255 scale with a hair of slack, so that a texel of
  // exactly the threshold byte passes GreaterEqual whatever the driver's
  // unorm-to-float rounding (the game compares bytes).
  std::string test;
  switch (func) {
    case scene::CompareFunc::Always: return;
    case scene::CompareFunc::Never: test = "false"; break;
    case scene::CompareFunc::Less: test = "a < r - 0.01"; break;
    case scene::CompareFunc::Equal: test = "abs(a - r) <= 0.01"; break;
    case scene::CompareFunc::LessEqual: test = "a <= r + 0.01"; break;
    case scene::CompareFunc::Greater: test = "a > r + 0.01"; break;
    case scene::CompareFunc::NotEqual: test = "abs(a - r) > 0.01"; break;
    case scene::CompareFunc::GreaterEqual: test = "a >= r - 0.01"; break;
  }
  c.fs_decl("uniform float u_alpha_ref;\nbool alpha_passes(float a, float r) { return " + test + "; }\n");
  c.fs_main(Stage::AlphaTest, "  if (!alpha_passes(c.a * 255.0, u_alpha_ref * 255.0)) discard;\n");
}

void light_struct(ShaderComposer& c) {
  // 48 bytes a light (std140): position and 1 / influence radius, signed
  // colour and effective radius / 3, glow radius / glow strength / negative
  // / hidden.
  c.fs_decl("struct Light { vec4 position_inv_cut; vec4 color_r3; vec4 extra; };\n");
}

void light_block(ShaderComposer& c, int capacity) {
  c.define("LIGHT_CAPACITY", std::to_string(capacity));
  c.fs_decl(R"(layout(std140) uniform Lights { Light u_lights[LIGHT_CAPACITY]; };
uniform int u_light_count;
)");
}

void attenuation(ShaderComposer& c, scene::Attenuation mode) {
  // scene::attenuation() without a branch or a division: d = max(distance,
  // 1), inv_d = 1/d, r3 = R/3, inv_cut = 1/influence radius. Each curve is
  // exactly 0 from the cut on (x or q clamps there), so the C++'s early
  // return needs no twin.
  std::string body;
  switch (mode) {
    case scene::Attenuation::Vanilla:
      body = R"(  float x = clamp(d * inv_cut * 4.0 - 3.0, 0.0, 1.0);
  float fade = 1.0 - x * x;
  return r3 * inv_d * fade * fade;
)";
      break;
    case scene::Attenuation::OpenMW:
      body = R"(  float x = clamp(d * inv_cut * 4.0 - 3.0, 0.0, 1.0);
  float f = 1.0 - (1.0 - x * x) * (1.0 - x * x);
  return r3 * inv_d * (1.0 - f);
)";
      break;
    case scene::Attenuation::Physical:
      body = R"(  float q = d * inv_cut;
  float w = clamp(1.0 - q * q * q * q, 0.0, 1.0);
  float a = r3 * inv_d;
  return a * a * w * w;
)";
      break;
    case scene::Attenuation::InverseSquare:
      // The one curve that is not 0 at its cut: the C++'s d >= cut test.
      body = R"(  float a = r3 * inv_d;
  return d * inv_cut < 1.0 ? a * a : 0.0;
)";
      break;
  }
  c.fs_decl("float attenuation(float r3, float inv_cut, float d, float inv_d) {\n" + body + "}\n");
  c.fs_decl(R"(vec3 light_term(Light L, vec3 p, vec3 n) {
  vec3 to = L.position_inv_cut.xyz - p;
  float d2 = dot(to, to);
  float inv = inversesqrt(max(d2, 1e-20));
  float d = max(d2 * inv, 1.0);
  float inv_d = min(inv, 1.0);
  float ndotl = d2 > 0.0 ? max(dot(n, to) * inv, 0.0) : 1.0;
  return attenuation(L.color_r3.w, L.position_inv_cut.w, d, inv_d) * ndotl * L.color_r3.rgb;
}
)");
}

void light_loop(ShaderComposer& c, LightLoop loop, const ShaderLimits& limits) {
  if (loop == LightLoop::All) {
    c.fs_decl(R"(vec3 point_lights(vec3 p, vec3 n) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) sum += light_term(u_lights[i], p, n);
  return sum;
}
)");
    return;
  }
  c.define("LIST_CAPACITY", std::to_string(limits.list_capacity));
  c.fs_decl("layout(std140) uniform DrawLights { Light u_draw_lights[LIST_CAPACITY]; };\n");
  if (loop == LightLoop::List) {
    c.fs_decl(R"(uniform int u_draw_light_count;
vec3 point_lights(vec3 p, vec3 n) {
  vec3 sum = vec3(0.0);
  for (int k = 0; k < u_draw_light_count; ++k) sum += light_term(u_draw_lights[k], p, n);
  return sum;
}
)");
    return;
  }
  // The draw's bounds cut into cells, each with the lights that reach it:
  // the fragment's world position picks its cell (so the cull knows depth,
  // unlike screen tiles). A cell is (first << 16) | count into the block.
  c.define("MAX_GRID_CELLS", std::to_string(kMaxGridCells));
  c.fs_decl(R"(uniform vec3 u_cell_origin;
uniform vec3 u_cell_scale;
uniform ivec3 u_cell_dims;
uniform int u_cells[MAX_GRID_CELLS];
vec3 point_lights(vec3 p, vec3 n) {
  ivec3 g = clamp(ivec3((p - u_cell_origin) * u_cell_scale), ivec3(0), u_cell_dims - 1);
  int cell = u_cells[(g.z * u_cell_dims.y + g.y) * u_cell_dims.x + g.x];
  int first = cell >> 16;
  int last = first + (cell & 0xFFFF);
  vec3 sum = vec3(0.0);
  for (int k = first; k < last; ++k) sum += light_term(u_draw_lights[k], p, n);
  return sum;
}
)");
}

void lighting(ShaderComposer& c, bool lit) {
  if (!lit) {  // lit = E: ambient and diffuse are zero
    c.fs_main(Stage::Lighting, "  c.rgb *= clamp(s.emissive, 0.0, 1.0);\n");
    return;
  }
  c.fs_decl("uniform vec3 u_ambient;\nuniform vec3 u_sun_color;\nuniform vec3 u_sun_dir;\n");
  c.fs_main(Stage::Lighting,
            R"(  vec3 lit = s.emissive + s.ambient * u_ambient + s.diffuse * u_sun_color * max(dot(n, u_sun_dir), 0.0);
  lit += s.diffuse * point_lights(p, n);
  c.rgb *= clamp(lit, 0.0, 1.0);
)");
}

void fog(ShaderComposer& c) {
  c.fs_decl(R"(uniform vec3 u_fog_color;
uniform float u_fog_start;
uniform float u_fog_end;
float fog_factor(float d) { return clamp((u_fog_end - d) / (u_fog_end - u_fog_start), 0.0, 1.0); }
)");
  c.fs_main(Stage::Fog, "  c.rgb = mix(u_fog_color, c.rgb, fog_factor(frag_dist));\n");
}

void light_glow(ShaderComposer& c, bool fog) {
  // The debug-ball test along the eye ray, but soft and only where the
  // surface lies beyond the front of the light's sphere; fogged by the
  // light's own distance.
  c.fs_decl(std::string(R"(vec3 light_glow(vec3 ray_origin, vec3 view_dir, float frag_dist) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    float R = u_lights[i].extra.x;
    float strength = u_lights[i].extra.y;
    if (strength <= 0.0 || R <= 0.0) continue;
    vec3 U = u_lights[i].position_inv_cut.xyz - ray_origin;
    float t = dot(U, view_dir);
    if (t <= 0.0) continue;
    float uu = dot(U, U);
    float d2 = uu - t * t;
    if (d2 >= R * R) continue;
    float lu = sqrt(uu);
    if (frag_dist <= lu - R) continue;
    float k = 1.0 - d2 / (R * R);
    k = k * k * k;
    k = k * k;
)") + (fog ? "    k *= fog_factor(lu);\n" : "") +
            R"(    sum += strength * k * abs(u_lights[i].color_r3.rgb);
  }
  return sum;
}
)");
  c.fs_main(Stage::LightGlow, "  c.rgb += light_glow(ray_origin, view_dir, frag_dist);\n");
}

void debug_lights(ShaderComposer& c, bool dropped, int capacity) {
  c.fs_decl("uniform float u_debug_radius;\nuniform int u_highlight_light;\n");
  // The highlighted light (a viewer's hovered row): its ball half as large again, the outer part of it a
  // ring in the highlight colour.
  c.define("HIGHLIGHT_RGB", "vec3(" + std::to_string(kHighlightRgb[0] / 255.0f) + ", " +
                                std::to_string(kHighlightRgb[1] / 255.0f) + ", " +
                                std::to_string(kHighlightRgb[2] / 255.0f) + ")");
  if (dropped) {
    c.define("DROPPED_VECTORS", std::to_string((capacity + 127) / 128));
    c.fs_decl(R"(uniform uvec4 u_dropped[DROPPED_VECTORS];
bool light_dropped(int i) { return (u_dropped[i >> 7][(i >> 5) & 3] & (1u << uint(i & 31))) != 0u; }
)");
  }
  // U from the eye to the light, V the unit view ray: dot(U,U) - dot(U,V)^2
  // is the ray's squared distance from the light. The nearest ball in front
  // of the surface wins.
  c.fs_decl(std::string(R"(vec3 debug_lights(vec3 surface, vec3 ray_origin, vec3 view_dir, float frag_dist) {
  float nearest = frag_dist;
  vec3 result = surface;
  for (int i = 0; i < u_light_count; ++i) {
    if (u_lights[i].extra.w != 0.0) continue;
    bool highlighted = i == u_highlight_light;
    float R = highlighted ? u_debug_radius * 1.5 : u_debug_radius;
    vec3 U = u_lights[i].position_inv_cut.xyz - ray_origin;
    float t = dot(U, view_dir);
    if (t <= 0.0 || t >= nearest) continue;
    float d2 = dot(U, U) - t * t;
    if (d2 >= R * R) continue;
    nearest = t;
    float rr = sqrt(max(d2, 0.0)) / R;
    vec3 col = abs(u_lights[i].color_r3.rgb);
    vec3 core = col;
    if (u_lights[i].extra.z != 0.0 && rr < 0.35) core = vec3(0.0);
)") + (dropped ? "    if (light_dropped(i)) core = mod(gl_FragCoord.x + gl_FragCoord.y, 6.0) < 3.0 ? col : surface;\n" : "") +
            R"(    result = highlighted ? (rr > 0.6 ? HIGHLIGHT_RGB : core) : rr > 0.8 ? vec3(1.0) - surface : core;
  }
  return result;
}
)");
  c.fs_main(Stage::Debug, "  c.rgb = debug_lights(clamp(c.rgb, 0.0, 1.0), ray_origin, view_dir, frag_dist);\n");
}

void opaque_output(ShaderComposer& c) {
  // The frame stays opaque: what is not blended writes alpha 1 (blended
  // draws leave the frame's alpha alone through their alpha blend factors).
  c.fs_main(Stage::Output, "  c.a = 1.0;\n");
}

}  // namespace lx::raster::pieces
