// lx render [data options] (--cell C | --model M) --out FILE.png: a cell (or one model) through the
// rasterizer (headless EGL, or --window), the ray tracer, or both side by
// side with their difference (--renderer compare). The renderers see only
// the scene; this file is where TES3 data, the camera and the PNG writer meet
// them.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/progress.h"
#include "core/strings.h"
#include "formats/image/raster_writer.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "lx/view_app.h"
#include "lx/world_loader.h"
#include "lx/world_options.h"
#include "raster/context.h"
#include "raster/image_diff.h"
#include "raster/renderer.h"
#include "scene/camera.h"
#include "scene/particles.h"
#include "tes3/cell_builder.h"
#include "tes3/model_view.h"
#include "tes3/textures.h"
#include "trace/trace.h"

namespace lx::cli {

namespace {

struct RenderArgs {
  DataOptions data;
  CellOptions cell;
  RenderChoices choices;
  bool json = false;
};

void write_png(const std::string& path, uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  write_file(p, image::encode_png(w, h, rgba));
}

nlohmann::json raster_stats_json(const raster::RenderStats& s, const raster::Context& c) {
  return {{"frame_ms", s.frame_ms},
          {"readback_ms", s.readback_ms},
          {"draw_calls", s.draw_calls},
          {"instances_culled", s.instances_culled},
          {"lights_uploaded", s.lights_uploaded},
          {"light_loop_passes", s.light_loop_passes},
          {"programs_built", s.programs_built},
          {"textures_compressed", s.textures_compressed},
          {"textures_decoded", s.textures_decoded},
          {"textures_failed", s.textures_failed},
          {"msaa_samples", s.msaa_samples},
          {"platform", c.platform()},
          {"gl_renderer", c.caps().renderer}};
}

nlohmann::json trace_stats_json(const trace::TraceStats& s) {
  return {{"seconds", s.seconds},
          {"primary_rays", s.primary_rays},
          {"shadow_rays", s.shadow_rays},
          {"bounce_rays", s.bounce_rays},
          {"rays_per_second", s.rays_per_second()},
          {"samples_per_pixel", s.samples_per_pixel}};
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The first frame, then `warm` more with the same camera (programs and
// textures resident), whose median is the warm frame time.
raster::Image rasterize(const scene::Scene& s, const scene::Camera& cam, const raster::RasterOptions& o, int warm,
                        Context& ctx, nlohmann::json& report) {
  auto t0 = std::chrono::steady_clock::now();
  auto gl = raster::Context::headless();
  double context_ms = ms_since(t0);
  raster::Renderer r(*gl, s, tes3::texture_decoder());
  raster::Image img = r.render(cam, o);
  for (const auto& w : r.warnings()) ctx.warn("raster: " + w);
  const raster::RenderStats& st = r.stats();
  report["raster"] = raster_stats_json(st, *gl);
  report["first_frame"]["context_ms"] = context_ms;
  report["first_frame"]["textures_and_meshes_ms"] = st.setup_ms;
  report["first_frame"]["programs_ms"] = st.programs_ms;
  report["first_frame"]["drawing_ms"] = st.frame_ms - st.programs_ms;
  report["first_frame"]["readback_ms"] = st.readback_ms;
  if (warm > 0) {
    std::vector<double> times;
    for (int i = 0; i < warm; ++i) {
      r.draw(cam, o);
      times.push_back(r.stats().frame_ms);
    }
    std::sort(times.begin(), times.end());
    report["raster"]["warm_frames"] = warm;
    report["raster"]["warm_frame_ms"] = times[times.size() / 2];
  }
  return img;
}

// Traces with a progress bar (tiles, rays per second); progressive mode
// rewrites `progressive_path` after each reported pass.
trace::TraceResult trace_scene(const scene::Scene& s, const scene::Camera& cam, const trace::TraceOptions& o,
                               const std::string& progressive_path, Context& ctx, nlohmann::json& report) {
  trace::Tracer tracer(s, tes3::texture_decoder());
  uint64_t tiles = uint64_t((o.width + o.tile_size - 1) / o.tile_size) * ((o.height + o.tile_size - 1) / o.tile_size);
  Progress bar("tracing", tiles * uint64_t(o.progressive_every > 0 ? o.spp : 1));
  uint64_t shown = 0;
  auto on_progress = [&](const trace::TraceProgress& p) {
    if (p.tiles_done > shown) {
      bar.advance(p.tiles_done - shown);
      shown = p.tiles_done;
    }
    bar.set_status(fmt::format("{}/{} tiles, {:.2f} Mrays/s", p.tiles_done, p.tiles_total,
                               p.stats.rays_per_second() / 1e6));
    return true;
  };
  trace::PassCallback on_pass;
  if (o.progressive_every > 0 && !progressive_path.empty())
    on_pass = [&](const trace::TraceResult& partial, int) {
      write_png(progressive_path, uint32_t(partial.color.width), uint32_t(partial.color.height), partial.rgba8);
    };
  trace::TraceResult r = tracer.render(cam, o, on_progress, on_pass);
  bar.finish();
  for (const auto& w : tracer.warnings()) ctx.warn("trace: " + w);
  report["trace"] = trace_stats_json(r.stats);
  report["trace"]["triangles"] = tracer.triangle_count();
  return r;
}

// Rasterizer | ray tracer | their difference (raster::diff_images: matching
// pixels dimmed, differing ones red by error), one row of three.
std::vector<uint8_t> side_by_side(const raster::Image& a, const raster::Image& b, const raster::Image& d) {
  size_t w = a.width, h = a.height;
  std::vector<uint8_t> out(w * 3 * h * 4);
  const raster::Image* parts[3] = {&a, &b, &d};
  for (size_t y = 0; y < h; ++y)
    for (int k = 0; k < 3; ++k)
      std::copy_n(parts[k]->pixels.data() + y * w * 4, w * 4, out.data() + (y * w * 3 + k * w) * 4);
  return out;
}

void run_render(RenderArgs& a, Context& ctx) {
  const RenderChoices& c = a.choices;
  if (c.out.empty() && !c.window) throw Error("lx render: --out FILE.png is required (or --window)");
  if (!c.exr.empty() && c.renderer == "raster") throw Error("lx render: --exr needs --renderer trace or compare");
  if (c.no_clamp && c.renderer != "trace") throw Error("lx render: --no-clamp needs --renderer trace");

  // --window is lx view's window, for a cell or a model.
  if (c.window) {
    if (int status = run_view(a.data, a.cell, c, "", ctx)) ctx.status = status;
    return;
  }

  BuiltScene built = build_scene(a.data, a.cell, c.model, c.time, ctx, "lx render");
  LoadedWorld& lw = built.lw;
  scene::Scene& s = built.scene;
  const nlohmann::json& missing = built.missing;
  double load_ms = built.load_ms, build_ms = built.build_ms;
  apply_scene_choices(s, c);
  scene::Framing framing;
  scene::Camera cam;
  if (!c.model.empty() && c.camera.empty() && c.look_at.empty()) {
    cam = scene::frame_object(s, float(c.width) / float(c.height), c.fov.value_or(45.0f));
    framing.description = "the model from the front";
  } else {
    cam = choose_camera(s, c, &framing);
  }
  if (!c.model.empty()) tes3::light_from_camera(s, cam);
  // Particles become quads facing this camera (both renderers draw them
  // as ordinary geometry).
  size_t particle_quads = scene::bake_particles(s, cam);
  raster::RasterOptions ro = raster_options(c);
  trace::TraceOptions to = trace_options(c);

  nlohmann::json report;
  report["cell"] = to_utf8(s.name, lw.encoding);
  report["renderer"] = c.renderer;
  report["width"] = c.width;
  report["height"] = c.height;
  report["lights"] = s.lights.size();
  report["instances"] = s.instances.size();
  report["particles"] = particle_quads;
  report["time"] = c.time;
  report["camera"] = {{"position", {cam.position.x, cam.position.y, cam.position.z}},
                      {"target", {cam.target.x, cam.target.y, cam.target.z}},
                      {"fov", cam.fov_degrees},
                      {"orthographic", cam.orthographic}};
  report["missing"] = missing;
  // The first frame from the start: plugins and archives indexed, the scene
  // built (every model parsed), then the renderer's parts (below).
  report["first_frame"] = {{"load_ms", load_ms}, {"scene_build_ms", build_ms}};
  report["view"] = {{"shows", framing.description}, {"cluster", framing.cluster}};
  if (framing.total) {
    report["view"]["objects"] = framing.objects;
    report["view"]["of"] = framing.total;
  }

  std::string summary;
  if (c.renderer == "raster") {
    raster::Image img = rasterize(s, cam, ro, c.warm_frames, ctx, report);
    write_png(c.out, img.width, img.height, img.pixels);
    // A one-off frame: its time is mostly the shader programs it compiled.
    summary = fmt::format("frame {:.0f} ms with {} shader programs compiled, {} draws, {} on {}",
                          report["raster"]["frame_ms"].get<double>(), report["raster"]["programs_built"].get<size_t>(),
                          report["raster"]["draw_calls"].get<size_t>(), report["raster"]["platform"].get<std::string>(),
                          report["raster"]["gl_renderer"].get<std::string>());
  } else if (c.renderer == "trace") {
    trace::TraceResult r = trace_scene(s, cam, to, c.out, ctx, report);
    write_png(c.out, uint32_t(r.color.width), uint32_t(r.color.height), r.rgba8);
    if (!c.exr.empty()) trace::write_exr(c.exr, r.color);
    summary = fmt::format("{:.2f} s, {:.2f} Mrays/s", r.stats.seconds, r.stats.rays_per_second() / 1e6);
  } else {
    raster::Image ri = rasterize(s, cam, ro, c.warm_frames, ctx, report);
    trace::TraceResult tr = trace_scene(s, cam, to, "", ctx, report);
    raster::Image ti(uint32_t(tr.color.width), uint32_t(tr.color.height));
    ti.pixels = tr.rgba8;
    raster::DiffOptions dopt;
    dopt.tolerance = c.compare_tolerance;
    raster::DiffResult d = raster::diff_images(ti, ri, dopt);
    write_png(c.out, ri.width * 3, ri.height, side_by_side(ri, ti, d.diff));
    if (!c.exr.empty()) trace::write_exr(c.exr, tr.color);
    report["compare"] = {{"tolerance", dopt.tolerance},
                         {"differing_share", d.differing_share},
                         {"max_delta", d.max_delta},
                         {"mean_delta", d.mean_delta}};
    summary = fmt::format("raster | trace | difference: {:.2f}% of pixels differ by more than {}, mean {:.2f}",
                          d.differing_share * 100.0, dopt.tolerance, d.mean_delta);
  }
  report["out"] = c.out;
  if (!c.exr.empty()) report["exr"] = c.exr;
  if (a.json) {
    ctx.print_json(report);
    return;
  }
  ctx.out << fmt::format("{}: {} ({}x{}, {}, {} lights): {}\n", c.out, report["cell"].get<std::string>(), c.width,
                         c.height, c.renderer, s.lights.size(), summary);
  ctx.out << fmt::format("view: {}\n", framing.description);
}

}  // namespace

void add_render(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("render", "Render a cell to PNG with the rasterizer, the ray tracer, or both");
  auto a = std::make_shared<RenderArgs>();
  add_data_options(cmd, a->data);
  add_cell_options(cmd, a->cell, true);
  add_render_options(cmd, a->choices);
  cmd->add_flag("--json", a->json, "Machine-readable summary (timings, rays, the camera used)");
  cmd->callback([&ctx, a, cmd] {
    a->choices.spp_given = cmd->count("--spp") > 0;  // --window: the trace's cap, as lx view takes it
    run_render(*a, ctx);
  });
}

}  // namespace lx::cli
