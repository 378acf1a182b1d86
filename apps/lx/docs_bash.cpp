// lx completion bash: a completion script whose tables (the commands under
// each command, their options, how each option's value completes) are
// printed from the CLI11 tree, and whose function _lx is the same every time.
// It uses plain bash 4, not the bash-completion package's helpers, so that it
// also works where only `complete` is there.
#include <cctype>
#include <sstream>

#include "lx/docs.h"

namespace lx::cli::docs {

namespace {

// Names go into the script between single quotes and into compgen -W lists:
// only characters that mean nothing to bash there. lx's names are all such;
// one that is not is left out rather than quoted.
bool safe(const std::string& s) {
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+' || c == ' '))
      return false;
  return true;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words)
    if (safe(w) && w.find(' ') == std::string::npos) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The options a command takes, its own then those of the commands above it.
std::vector<const CLI::Option*> options_of(const CLI::App& app) {
  std::vector<const CLI::Option*> out;
  for (const CLI::Option* o : visible_options(app))
    if (!o->get_positional()) out.push_back(o);
  for (const CLI::Option* o : inherited_options(app)) out.push_back(o);
  return out;
}

std::string value_reply(const Value& v) {
  switch (v.completion) {
    case Value::Completion::words: return "'words " + join(v.choices) + "'";
    case Value::Completion::file: return "file";
    case Value::Completion::dir: return "dir";
    case Value::Completion::none: break;
  }
  return "none";
}

// _lx: find the command the words before the cursor name, passing over
// options, the values of those that take one, and arguments; then complete
// an option's value, an option, a command or a file.
const char* const kFunction = R"(_lx_compgen() { mapfile -t COMPREPLY < <(compgen "$@"); }

_lx() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} path='' word opt='' prefix='' i REPLY
  for ((i = 1; i < COMP_CWORD; i++)); do
    word=${COMP_WORDS[i]}
    if [[ $word == -* ]]; then
      # bash splits --opt=value at '=' (COMP_WORDBREAKS): then the value is two words on.
      if [[ $word != *=* ]] && _lx_value "$path" "$word"; then
        if [[ ${COMP_WORDS[i+1]} == = ]]; then ((i += 2)); else ((i += 1)); fi
      fi
    else
      _lx_subcommands "$path"
      if [[ " $REPLY " == *" $word "* ]]; then path=${path:+$path }$word; fi
    fi
  done

  if [[ $cur == = ]]; then
    opt=$prev cur=''
  elif [[ $prev == = ]] && ((COMP_CWORD >= 2)); then
    opt=${COMP_WORDS[COMP_CWORD-2]}
  elif [[ $cur == -*=* ]]; then
    opt=${cur%%=*} prefix=${cur%%=*}= cur=${cur#*=}
  elif [[ $prev == -* && $prev != *=* ]]; then
    opt=$prev
  fi
  if [[ -n $opt ]] && _lx_value "$path" "$opt"; then
    case $REPLY in
      file) compopt -o filenames 2>/dev/null; _lx_compgen -f -- "$cur" ;;
      dir) compopt -o filenames 2>/dev/null; _lx_compgen -d -- "$cur" ;;
      words\ *) _lx_compgen -W "${REPLY#words }" -- "$cur" ;;
      *) COMPREPLY=() ;;
    esac
    if [[ -n $prefix ]]; then COMPREPLY=("${COMPREPLY[@]/#/$prefix}"); fi
    return 0
  fi

  if [[ $cur == -* ]]; then
    _lx_options "$path"
    _lx_compgen -W "$REPLY" -- "$cur"
    return 0
  fi
  _lx_subcommands "$path"
  local words=$REPLY
  # A command with neither subcommands nor arguments takes only options next.
  if [[ -z $words ]] && ! _lx_arguments "$path"; then _lx_options "$path"; words=$REPLY; fi
  COMPREPLY=()
  if [[ -n $words ]]; then _lx_compgen -W "$words" -- "$cur"; fi
  if _lx_arguments "$path"; then
    compopt -o filenames 2>/dev/null
    mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -- "$cur")
  fi
  return 0
}

complete -F _lx lx
)";

}  // namespace

std::string bash_completion(const CLI::App& root) {
  std::vector<Command> all;
  for (const Command& c : commands(root))
    if (safe(c.path)) all.push_back(c);
  std::ostringstream out;
  out << "# bash completion for lx (lxengine " << version() << "), printed by lx completion bash.\n"
      << "# Made from lx's own commands and options: print it again after upgrading lx rather than edit it.\n\n";

  out << "# _lx_subcommands COMMAND: the commands under COMMAND (\"\" is lx itself), in REPLY.\n"
      << "_lx_subcommands() {\n  case $1 in\n";
  for (const Command& c : all) {
    std::vector<std::string> names;
    for (const CLI::App* s : subcommands(*c.app)) names.push_back(s->get_name());
    if (!names.empty()) out << "    '" << c.path << "') REPLY='" << join(names) << "' ;;\n";
  }
  out << "    *) REPLY='' ;;\n  esac\n}\n\n";

  out << "# _lx_options COMMAND: the options COMMAND takes, in REPLY.\n_lx_options() {\n  case $1 in\n";
  for (const Command& c : all) {
    std::vector<std::string> names;
    for (const CLI::Option* o : options_of(*c.app))
      for (const std::string& n : option_names(*o)) names.push_back(n);
    out << "    '" << c.path << "') REPLY='" << join(names) << "' ;;\n";
  }
  out << "    *) REPLY='' ;;\n  esac\n}\n\n";

  out << "# _lx_value COMMAND OPTION: how OPTION's value completes, in REPLY: file, dir, none (nothing to\n"
      << "# offer: a number, say) or 'words A B'. Fails for a flag or an option COMMAND does not take.\n"
      << "_lx_value() {\n  case \"$1|$2\" in\n";
  for (const Command& c : all)
    for (const CLI::Option* o : options_of(*c.app)) {
      Value v = value_of(*o);
      if (v.flag) continue;
      std::string keys;
      for (const std::string& n : option_names(*o))
        if (safe(n)) keys += (keys.empty() ? "'" : " | '") + c.path + "|" + n + "'";
      if (!keys.empty()) out << "    " << keys << ") REPLY=" << value_reply(v) << " ;;\n";
    }
  out << "    *) return 1 ;;\n  esac\n}\n\n";

  out << "# _lx_arguments COMMAND: succeeds where COMMAND takes arguments (completed as files).\n"
      << "_lx_arguments() {\n  case $1 in\n";
  for (const Command& c : all)
    for (const CLI::Option* o : visible_options(*c.app))
      if (o->get_positional()) {
        out << "    '" << c.path << "') return 0 ;;\n";
        break;
      }
  out << "  esac\n  return 1\n}\n\n" << kFunction;
  return out.str();
}

}  // namespace lx::cli::docs
