// lx view --script FILE: the viewer driven one command a line, so that tests
// (and docs screenshots) run the real window. The file is read and checked
// whole before the window opens, so a typo fails at once with its line.
//
//   cell NAME                  load a cell (interior name or exterior X,Y) and frame it
//   camera X,Y,Z LX,LY,LZ      eye and look-at point (as lx render --camera/--look-at)
//   set OPTION VALUE           light-mode, max-lights, attenuation, fog, msaa, glow, debug-lights,
//                              debug-radius, anisotropy, panels (on|off), camera-mode (fly|orbit),
//                              light.N (on|off; N as the Lights panel counts, from 0), lights (all of them)
//   resize W H                 the window's size (waits until the framebuffer follows)
//   key NAME                   one key press as the viewer handles it (F1..F5, F12, ESCAPE)
//   wait FRAMES                draw this many frames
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
