#include "framework/lua_phase_script.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "framework/errors.hpp"
#include "framework/locations.hpp"
#include "framework/lua_sandbox.hpp"
#include "framework/measure.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace rockdem::lua {

namespace {

class LuaPhaseScript final : public PhaseScript {
 public:
  explicit LuaPhaseScript(const ScriptSpec& spec) : spec_(spec) {
    L_ = new_state(spec.unsafe, std::filesystem::path(spec.path).parent_path().string(), spec.path);
    // Compiled now, so that `rockdem check` reports a syntax error before anything runs.
    if (luaL_loadfilex(L_, spec.path.c_str(), "t") != LUA_OK) {
      std::string msg = lua_type(L_, -1) == LUA_TSTRING ? lua_tostring(L_, -1) : spec.path + ": cannot load the script";
      close_state(L_);
      L_ = nullptr;
      throw ConfigError(msg);
    }
    lua_setfield(L_, LUA_REGISTRYINDEX, "rockdem_chunk");
  }
  ~LuaPhaseScript() override {
    if (L_) close_state(L_);
  }
  uint64_t every() const override { return spec_.every; }

  void begin(Simulation& sim, std::vector<Controller*>& ctl, const Measures& m) override {
    bind(sim, ctl, m, 0);
    start_step_ = sim.scene.step;
    push_api();
    lua_setglobal(L_, "run");
    add_run_helpers();
    lua_getfield(L_, LUA_REGISTRYINDEX, "rockdem_chunk");
    call(0);
    lua_getglobal(L_, "begin");
    if (lua_isfunction(L_, -1)) {
      lua_getglobal(L_, "run");
      call(1);
    } else {
      lua_pop(L_, 1);
    }
    lua_getglobal(L_, "update");
    if (!lua_isfunction(L_, -1)) throw ConfigError(spec_.path + ": the script must define a function update(run)");
    lua_pop(L_, 1);
  }

  bool update(Simulation& sim, std::vector<Controller*>& ctl, const Measures& m, double peak) override {
    bind(sim, ctl, m, peak);
    lua_getglobal(L_, "update");
    lua_getglobal(L_, "run");
    call(1);
    return finished_;
  }

 private:
  void bind(Simulation& sim, std::vector<Controller*>& ctl, const Measures& m, double peak) {
    sim_ = &sim;
    ctl_ = &ctl;
    m_ = m;
    peak_ = peak;
  }
  // The setters written on top of run.set (run.set_platen_velocity, …) are Lua, in lua/rockdem.lua.
  void add_run_helpers() {
    const std::string lib = (data_dir() / "lua" / "rockdem.lua").string();
    if (luaL_loadfilex(L_, lib.c_str(), "t") != LUA_OK) throw ConfigError(lib + ": cannot load the Lua library");
    protected_call(L_, 0, 1);
    lua_getfield(L_, -1, "add_run_helpers");
    lua_remove(L_, -2);
    lua_getglobal(L_, "run");
    call(1);
  }
  // Each call (the chunk, begin, every update) has the whole budget: a runaway call ends, a long run does not.
  void call(int nargs) {
    set_instruction_budget(L_, spec_.instructions);
    protected_call(L_, nargs, 0);
  }

  static LuaPhaseScript& self(lua_State* L) {
    return *static_cast<LuaPhaseScript*>(lua_touserdata(L, lua_upvalueindex(1)));
  }
  template <double Measures::*Field>
  static int measure(lua_State* L) {
    lua_pushnumber(L, self(L).m_.*Field);
    return 1;
  }
  // A quantity given as a number (SI) or a string with a unit of the expected dimension.
  static double quantity(lua_State* L, int arg, const units::Dim& dim, const char* fn) {
    if (lua_type(L, arg) == LUA_TNUMBER) return lua_tonumber(L, arg);
    if (lua_type(L, arg) == LUA_TSTRING) {
      bool has_unit = false;
      try {
        units::Quantity q = units::parse(lua_tostring(L, arg), has_unit);
        if (has_unit && !(q.dim == dim))
          luaL_error(L, "run.%s: '%s' has dimension %s, expected %s", fn, lua_tostring(L, arg), units::si_name(q.dim).c_str(),
                     units::si_name(dim).c_str());
        return q.value;
      } catch (const std::invalid_argument& e) {
        luaL_error(L, "run.%s: '%s': %s", fn, lua_tostring(L, arg), e.what());
      }
    }
    luaL_error(L, "run.%s: expected a number in %s", fn, units::si_name(dim).c_str());
    return 0;
  }
  // Sets `what` on every controller of the phase that has it (optionally only those on the named walls).
  // The walls are argument `walls_arg`: a name, a list of names, or nothing.
  static int set_on_controllers(lua_State* L, const char* fn, const char* what, double value, const char* kind, int walls_arg) {
    LuaPhaseScript& s = self(L);
    std::vector<std::string> only;
    if (lua_istable(L, walls_arg)) {
      for (lua_Integer k = 1; k <= luaL_len(L, walls_arg); ++k) {
        lua_geti(L, walls_arg, k);
        only.push_back(luaL_checkstring(L, -1));
        lua_pop(L, 1);
      }
    } else if (lua_isstring(L, walls_arg)) {
      only.push_back(lua_tostring(L, walls_arg));
    }
    int changed = 0;
    for (Controller* c : *s.ctl_) {
      if (c->kind() != kind) continue;
      if (!only.empty()) {
        auto walls = c->wall_names();
        bool match = false;
        for (const auto& w : only) match = match || std::find(walls.begin(), walls.end(), w) != walls.end();
        if (!match) continue;
      }
      try {
        changed += c->set(what, value);
      } catch (const std::invalid_argument& e) {
        return luaL_error(L, "run.%s: %s", fn, e.what());
      }
    }
    if (changed == 0) return luaL_error(L, "run.%s: no %s controller in this phase%s", fn, kind, only.empty() ? "" : " on those walls");
    return 0;
  }

  void push_api() {
    lua_newtable(L_);
    auto add = [&](const char* name, lua_CFunction f) {
      lua_pushlightuserdata(L_, this);
      lua_pushcclosure(L_, f, 1);
      lua_setfield(L_, -2, name);
    };
    add("step", [](lua_State* L) { lua_pushinteger(L, lua_Integer(self(L).sim_->scene.step)); return 1; });
    add("phase_step", [](lua_State* L) {
      lua_pushinteger(L, lua_Integer(self(L).sim_->scene.step - self(L).start_step_));
      return 1;
    });
    add("time", [](lua_State* L) { lua_pushnumber(L, self(L).sim_->scene.time); return 1; });
    add("axial_strain", measure<&Measures::axial_strain>);
    add("lateral_strain", measure<&Measures::lateral_strain>);
    add("volumetric_strain", measure<&Measures::volumetric_strain>);
    add("axial_stress", measure<&Measures::axial_stress>);
    add("lateral_stress", measure<&Measures::lateral_stress>);
    add("deviator", measure<&Measures::deviator>);
    add("kinetic_energy", measure<&Measures::kinetic_energy>);
    add("unbalanced_ratio", measure<&Measures::unbalanced_ratio>);
    add("mean_stress", [](lua_State* L) {
      const Measures& m = self(L).m_;
      lua_pushnumber(L, 0.5 * (m.axial_stress + m.lateral_stress));
      return 1;
    });
    add("peak", [](lua_State* L) { lua_pushnumber(L, std::max(0.0, self(L).peak_)); return 1; });
    add("wall_stress", [](lua_State* L) {
      LuaPhaseScript& s = self(L);
      const char* name = luaL_checkstring(L, 1);
      int w = s.sim_->scene.wall_index(name);
      if (w < 0) return luaL_error(L, "run.wall_stress: no wall named '%s'", name);
      lua_pushnumber(L, wall_stress(s.sim_->scene, w));
      return 1;
    });
    add("stress_tensor", [](lua_State* L) {
      const Measures& m = self(L).m_;
      lua_newtable(L);
      lua_pushnumber(L, m.sxx), lua_setfield(L, -2, "xx");
      lua_pushnumber(L, m.syy), lua_setfield(L, -2, "yy");
      lua_pushnumber(L, m.sxy), lua_setfield(L, -2, "xy");
      return 1;
    });
    add("bonds", [](lua_State* L) {
      LuaPhaseScript& s = self(L);
      lua_newtable(L);
      lua_pushinteger(L, lua_Integer(s.m_.bonds_intact)), lua_setfield(L, -2, "intact");
      lua_pushinteger(L, lua_Integer(s.sim_->events.size())), lua_setfield(L, -2, "broken");
      const BreakCounts by_mode = count_breaks(s.sim_->events);
      for (size_t k = 1; k < break_modes.size(); ++k) lua_pushinteger(L, lua_Integer(by_mode[k])), lua_setfield(L, -2, break_modes[k].name);
      return 1;
    });
    // run.set(kind, setting, value [, walls]): a setting of the phase's controllers of that kind, validated by
    // the settings table the kind registered (unit and range), as a scenario's value would be.
    add("set", [](lua_State* L) {
      const Catalog& cat = Catalog::get();
      const char* kind = luaL_checkstring(L, 1);
      const char* setting = luaL_checkstring(L, 2);
      const auto* entry = cat.controllers.find(kind);
      if (!entry) return luaL_error(L, "run.set: unknown controller kind '%s', expected one of: %s", kind, cat.controllers.names().c_str());
      const ParamSpec* spec = entry->info.settings.find(setting);
      if (!spec) {
        std::string known;
        for (const auto& sp : entry->info.settings.specs()) known += (known.empty() ? "" : ", ") + sp.name;
        return luaL_error(L, "run.set: a %s has no setting '%s' that a script may change, expected one of: %s", kind, setting,
                          known.empty() ? "(none)" : known.c_str());
      }
      const double value = quantity(L, 3, spec->dim, "set");
      if (!std::isfinite(value)) return luaL_error(L, "run.set: %s %s must be a finite number", kind, setting);
      if (const std::string why = spec->number_error(value); !why.empty()) return luaL_error(L, "run.set: %s %s: %s", kind, setting, why.c_str());
      return set_on_controllers(L, "set", setting, value, kind, 4);
    });
    add("set_damping", [](lua_State* L) {
      double a = luaL_checknumber(L, 1);
      if (!(a >= 0 && a < 1)) return luaL_error(L, "run.set_damping: %f is out of range, expected 0 <= alpha < 1", a);
      self(L).sim_->scene.local_damping = a;
      return 0;
    });
    add("finish", [](lua_State* L) { self(L).finished_ = true; return 0; });
    add("record", [](lua_State* L) {
      LuaPhaseScript& s = self(L);
      std::string name = luaL_checkstring(L, 1);
      double v = luaL_checknumber(L, 2);
      if (std::find(s.spec_.columns.begin(), s.spec_.columns.end(), name) == s.spec_.columns.end())
        return luaL_error(L, "run.record: column '%s' is not declared in this phase's lua.columns", name.c_str());
      s.sim_->user_values[name] = v;
      return 0;
    });
    add("log", [](lua_State* L) {
      self(L).sim_->log.line(std::string("lua: ") + luaL_checkstring(L, 1));
      return 0;
    });
    // run.args: the phase's values, quantities converted to SI.
    lua_newtable(L_);
    auto push_scalar = [&](const std::string& text) {
      bool has_unit = false;
      try {
        lua_pushnumber(L_, units::parse(text, has_unit).value);
      } catch (const std::invalid_argument&) {
        lua_pushstring(L_, text.c_str());
      }
    };
    if (spec_.args.IsMap())
      for (const auto& kv : spec_.args) {
        const std::string key = kv.first.as<std::string>();
        if (kv.second.IsSequence()) {  // a list of values: a Lua array
          lua_newtable(L_);
          for (size_t k = 0; k < kv.second.size(); ++k) {
            push_scalar(kv.second[k].Scalar());
            lua_seti(L_, -2, lua_Integer(k + 1));
          }
        } else {
          push_scalar(kv.second.Scalar());
        }
        lua_setfield(L_, -2, key.c_str());
      }
    lua_setfield(L_, -2, "args");
  }

  ScriptSpec spec_;
  lua_State* L_ = nullptr;
  Simulation* sim_ = nullptr;
  std::vector<Controller*>* ctl_ = nullptr;
  Measures m_;
  double peak_ = 0;
  uint64_t start_step_ = 0;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<PhaseScript> make_phase_script(const ScriptSpec& spec) { return std::make_unique<LuaPhaseScript>(spec); }

}  // namespace rockdem::lua
