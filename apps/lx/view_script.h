// lx view --script FILE: the viewer driven one command a line, so that tests
// (and docs screenshots) run the real window. The file is read and checked
// whole before the window opens, so a typo fails at once with its line.
//
//   cell NAME                  load a cell (interior name or exterior X,Y) and frame it; it is built on a worker
//                              while frames are drawn under a progress bar, and the next command runs once it
//                              is shown (a cell that does not exist fails the script with the line)
//   camera X,Y,Z LX,LY,LZ      eye and look-at point (as lx render --camera/--look-at)
//   set OPTION VALUE           light-mode, max-lights, attenuation, fog, msaa, glow, debug-lights,
//                              debug-radius, anisotropy, panels (on|off), camera-mode (fly|orbit),
//                              light.N (on|off; N as the Lights panel counts, from 0), lights (all of them),
//                              wireframe (on|off), highlight-light (N as light.N, -1 none: its debug ball ringed),
//                              view (raster|trace|split: the trace over the view, or raster | trace | difference
//                              in thirds; trace and split start the trace), trace-spp (the trace's cap, 1024)
//   resize W H                 the window's size (waits until the framebuffer follows)
//   key NAME                   one key press as the viewer handles it (F1..F5, F (frame the pick), T (trace on
//                              or off), Y (view raster, trace, split), F10, F12, ESCAPE)
//   click X Y                  a left click on window pixel (X, Y) (from the top left; picked through the pixel's
//                              centre): picks what is under it, or nothing over the sky
//   state PATH                 what the panels show, as JSON: cell, camera, options, the pick (instance, source,
//                              object name and tags, textures, placeholder, bounds, the lights its draw got and
//                              those the slot limit dropped), the lights with their flags, counts, and frame_ms:
//                              the mean wall time of the frames drawn since the last state (or the start), each
//                              from its events to its swap, less script work (commands, screenshots, cell loads)
//                              and the trace's pacing; trace: running, samples, spp_cap, mrays_per_s, view, phase;
//                              load, the last cell load: cell, done and total (references), frames_while_loading,
//                              ms, error (LX_VIEW_LOAD_DELAY_MS=N, a test hook, sleeps N ms a reference)
//   wait FRAMES                draw this many frames
//   trace PASSES               trace the view (switching to the trace view from raster) until the window shows
//                              PASSES samples per pixel, and hold it there: the picture lx render --renderer trace
//                              --spp PASSES makes of the view (a camera move traces it to PASSES again; T or
//                              set trace-spp go on to the cap); fails with the line after 300 s
//   screenshot PATH            the window's framebuffer as PNG (panels included when shown)
//   quit
// Blank lines and lines starting with # are skipped.
#pragma once

#include <string>
#include <vector>

namespace lx::cli {

struct ScriptLine {
  int line = 0;
  std::string command;            // the first word
  std::vector<std::string> args;  // the rest, split on spaces (cell: one argument, the rest of the line)
};

struct Script {
  std::string file;
  std::vector<ScriptLine> lines;
  // "FILE:LINE: message", for errors found while the script runs.
  std::string where(const ScriptLine& l) const;
};

// Throws lx::Error "FILE:LINE: ..." for an unknown command or a wrong
// number of arguments.
Script read_script(const std::string& path);
Script parse_script(const std::string& text, const std::string& file);

}  // namespace lx::cli
