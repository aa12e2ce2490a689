#include "framework/lua_sandbox.hpp"

#include <lua.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/locations.hpp"
#include "framework/units.hpp"

namespace rockdem::lua {

namespace {

// require(name): a Lua file from the script's folder or the project's lua/ folder, text only, loaded once.
// C++ objects live only in the inner block: a Lua error unwinds by longjmp, past their destructors.
int sandboxed_require(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "rockdem_loaded");  // index 2
  lua_getfield(L, -1, name);
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "rockdem_script_dir");
  const char* script_dir = lua_tostring(L, -1);
  bool found = false;
  {  // C++ objects end inside this block: lua_error does not return through their destructors
    std::string rel = name;
    for (char& c : rel)
      if (c == '.') c = '/';
    const auto data = find_data_dir();
    const std::string dirs[2] = {script_dir && *script_dir ? script_dir : ".", data ? (*data / "lua").string() : ""};
    std::string looked;
    for (const std::string& d : dirs) {
      if (d.empty()) continue;
      const std::string path = d + "/" + rel + ".lua";
      looked += (looked.empty() ? "" : ", ") + path;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) continue;
      lua_pushstring(L, path.c_str());
      found = true;
      break;
    }
    if (!found) {
      luaL_where(L, 1);
      lua_pushstring(L, ("module '" + std::string(name) + "' not found in the script's folder or in rockdem's lua/ folder (looked in " +
                         looked + (data ? "" : "; rockdem's data folder was not found, ROCKDEM_DATA names it") + ")").c_str());
      lua_concat(L, 2);
    }
  }
  if (!found) return lua_error(L);
  if (luaL_loadfilex(L, lua_tostring(L, -1), "t") != LUA_OK) return lua_error(L);
  lua_call(L, 0, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, 2, name);
  return 1;
}

// load() that accepts text chunks only: precompiled bytecode can break the sandbox.
int text_load(lua_State* L) {
  lua_settop(L, 4);
  lua_pushstring(L, "t");
  lua_replace(L, 3);
  lua_getfield(L, LUA_REGISTRYINDEX, "rockdem_load");
  lua_insert(L, 1);
  lua_call(L, 4, LUA_MULTRET);
  return lua_gettop(L);
}

// What every state carries beside Lua's own data: its memory account and its instruction budget.
struct Limits {
  size_t used = 0;
  uint64_t left = 0;  // instructions, counted in blocks of `hook_every`
  bool budget_hit = false, memory_hit = false;
  uint64_t budget = 0;
  std::string script;
};

constexpr int hook_every = 1000;
uint64_t scenario_instructions = default_scenario_instructions;

void* limited_alloc(void* ud, void* ptr, size_t old_size, size_t new_size) {
  auto* lim = static_cast<Limits*>(ud);
  if (!ptr) old_size = 0;  // then old_size is the type of the new object, not a size
  if (new_size == 0) {
    std::free(ptr);
    lim->used -= old_size;
    return nullptr;
  }
  if (new_size > old_size && lim->used + (new_size - old_size) > memory_limit) {
    lim->memory_hit = true;
    return nullptr;
  }
  void* out = std::realloc(ptr, new_size);
  if (out) lim->used = lim->used - old_size + new_size;
  return out;
}

Limits& limits(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return *static_cast<Limits*>(ud);
}

// "file:line:" of the innermost Lua code running, or "" when there is none.
std::string where_running(lua_State* L, int from_level) {
  lua_Debug ar;
  for (int level = from_level; lua_getstack(L, level, &ar); ++level) {
    lua_getinfo(L, "Sl", &ar);
    if (ar.currentline > 0) return std::string(ar.short_src) + ":" + std::to_string(ar.currentline) + ": ";
  }
  return "";
}

void count_hook(lua_State* L, lua_Debug*) {
  Limits& lim = limits(L);
  if (lim.left > hook_every) {
    lim.left -= hook_every;
    return;
  }
  lim.budget_hit = true;
  {  // the message's string is gone before lua_error longjmps
    const std::string msg = where_running(L, 0) + "the script ran past its budget of " + std::to_string(lim.budget) +
                            " Lua instructions (an endless loop?), expected it to return sooner or a larger budget";
    lua_pushstring(L, msg.c_str());
  }
  lua_error(L);
}

// The message handler of every protected call: an error value that is not a string says where it was raised
// and what it was, so that error(42) or error({}) point somewhere.
int message_handler(lua_State* L) {
  if (lua_type(L, 1) == LUA_TSTRING) return 1;
  std::string value;
  switch (lua_type(L, 1)) {
    case LUA_TNUMBER: value = lua_isinteger(L, 1) ? std::to_string(lua_tointeger(L, 1)) : std::to_string(lua_tonumber(L, 1)); break;
    case LUA_TBOOLEAN: value = lua_toboolean(L, 1) ? "true" : "false"; break;
    case LUA_TNIL: value = "nil"; break;
    default: value = std::string("a ") + luaL_typename(L, 1); break;
  }
  const std::string msg = where_running(L, 1) + "error raised with " + value + " instead of a message string";
  lua_pushstring(L, msg.c_str());
  return 1;
}

}  // namespace

void set_scenario_instructions(uint64_t n) { scenario_instructions = n; }

void set_instruction_budget(lua_State* L, uint64_t n) {
  Limits& lim = limits(L);
  lim.left = n;
  lim.budget = n;
  lim.budget_hit = false;
  lua_sethook(L, count_hook, LUA_MASKCOUNT, hook_every);
}

void protected_call(lua_State* L, int nargs, int nresults) {
  const int base = lua_gettop(L) - nargs;
  lua_pushcfunction(L, message_handler);
  lua_insert(L, base);
  const int status = lua_pcall(L, nargs, nresults, base);
  lua_remove(L, base);
  if (status == LUA_OK) return;
  Limits& lim = limits(L);
  std::string msg = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "error";
  lua_pop(L, 1);
  if (status == LUA_ERRMEM || lim.memory_hit) {
    lim.memory_hit = false;
    msg = (lim.script.empty() ? std::string("lua") : lim.script) + ": the script needs more than the " +
          std::to_string(memory_limit >> 20) + " MB of memory a Lua script may use, expected less";
  }
  throw ConfigError(msg);
}

lua_State* new_state(bool unsafe, const std::string& script_dir, const std::string& script) {
  auto* lim = new Limits;
  lim->script = script;
  lua_State* L = lua_newstate(limited_alloc, lim);
  if (!L) {
    delete lim;
    throw SimulationError("cannot create a Lua state (out of memory)");
  }
  set_instruction_budget(L, default_call_instructions);
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "rockdem_loaded");
  lua_pushstring(L, script_dir.c_str());
  lua_setfield(L, LUA_REGISTRYINDEX, "rockdem_script_dir");
  if (unsafe) {
    luaL_openlibs(L);
    return L;
  }
  const luaL_Reg libs[] = {{"_G", luaopen_base}, {LUA_TABLIBNAME, luaopen_table}, {LUA_STRLIBNAME, luaopen_string},
                           {LUA_MATHLIBNAME, luaopen_math}, {LUA_UTF8LIBNAME, luaopen_utf8}};
  for (const auto& lib : libs) {
    luaL_requiref(L, lib.name, lib.func, 1);
    lua_pop(L, 1);
  }
  // os: only the clock and the date; nothing that runs programs or touches files.
  luaL_requiref(L, "os_full", luaopen_os, 0);
  lua_newtable(L);
  for (const char* f : {"clock", "time", "date", "difftime"}) {
    lua_getfield(L, -2, f);
    lua_setfield(L, -2, f);
  }
  lua_setglobal(L, "os");
  lua_pop(L, 1);
  for (const char* f : {"dofile", "loadfile"}) {
    lua_pushnil(L);
    lua_setglobal(L, f);
  }
  lua_getglobal(L, "load");
  lua_setfield(L, LUA_REGISTRYINDEX, "rockdem_load");
  lua_pushcfunction(L, text_load);
  lua_setglobal(L, "load");
  lua_pushcfunction(L, sandboxed_require);
  lua_setglobal(L, "require");
  return L;
}

namespace {

std::string number_text(lua_State* L, int idx) {
  if (lua_isinteger(L, idx)) return std::to_string(lua_tointeger(L, idx));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", lua_tonumber(L, idx));
  return buf;
}

// A Lua value as a YAML node: a table with keys 1..n is a list, any other table a map.
YAML::Node to_yaml(lua_State* L, int idx, int depth, const std::string& path, const std::string& file) {
  idx = lua_absindex(L, idx);
  if (depth > 64) throw ConfigError(file + ": " + path + ": tables nested too deep (a cycle?)");
  switch (lua_type(L, idx)) {
    case LUA_TNUMBER: return YAML::Node(number_text(L, idx));
    case LUA_TSTRING: return YAML::Node(std::string(lua_tostring(L, idx)));
    case LUA_TBOOLEAN: return YAML::Node(lua_toboolean(L, idx) ? "true" : "false");
    case LUA_TTABLE: {
      const lua_Integer n = lua_Integer(lua_rawlen(L, idx));  // raw: a metamethod could raise an error outside any protected call
      size_t count = 0;
      lua_pushnil(L);
      while (lua_next(L, idx)) {
        ++count;
        lua_pop(L, 1);
      }
      if (n > 0 && size_t(n) == count) {
        YAML::Node seq(YAML::NodeType::Sequence);
        for (lua_Integer k = 1; k <= n; ++k) {
          lua_rawgeti(L, idx, k);
          seq.push_back(to_yaml(L, -1, depth + 1, path + "[" + std::to_string(k - 1) + "]", file));
          lua_pop(L, 1);
        }
        return seq;
      }
      YAML::Node map(YAML::NodeType::Map);
      lua_pushnil(L);
      while (lua_next(L, idx)) {
        if (lua_type(L, -2) != LUA_TSTRING)
          throw ConfigError(file + ": " + (path.empty() ? "(top level)" : path) +
                            ": a table mixes list entries and named keys, or has a non-string key");
        std::string key = lua_tostring(L, -2);
        map[key] = to_yaml(L, -1, depth + 1, path.empty() ? key : path + "." + key, file);
        lua_pop(L, 1);
      }
      return map;
    }
    default:
      throw ConfigError(file + ": " + (path.empty() ? "(top level)" : path) + ": a " +
                        lua_typename(L, lua_type(L, idx)) + " cannot be a scenario value");
  }
}

struct StateGuard {
  lua_State* L;
  ~StateGuard() {
    if (L) close_state(L);
  }
};

}  // namespace

void close_state(lua_State* L) {
  Limits* lim = &limits(L);
  lua_close(L);
  delete lim;
}

YAML::Node load_scenario(const std::string& path, bool unsafe) {
  if (!std::filesystem::is_regular_file(path)) throw ConfigError(path + ": cannot open scenario file: no such file");
  StateGuard g{new_state(unsafe, std::filesystem::path(path).parent_path().string(), path)};
  lua_State* L = g.L;
  set_instruction_budget(L, scenario_instructions);
  if (luaL_loadfilex(L, path.c_str(), "t") != LUA_OK) throw ConfigError(std::string(lua_tostring(L, -1)));
  protected_call(L, 0, 1);
  if (!lua_istable(L, -1)) throw ConfigError(path + ": a Lua scenario must return a table (the same keys as a YAML scenario)");
  return to_yaml(L, -1, 0, "", path);
}

}  // namespace rockdem::lua
