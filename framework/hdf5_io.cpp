#include "framework/hdf5_io.hpp"

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/hdf5_file.hpp"

namespace rockdem {

namespace {

// Names are joined with '\n' into one string attribute: simple, and readable from h5dump.
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "\n" : "") + v[i];
  return s;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  if (s.empty()) return out;
  size_t start = 0;
  while (true) {
    size_t e = s.find('\n', start);
    out.push_back(s.substr(start, e == std::string::npos ? std::string::npos : e - start));
    if (e == std::string::npos) break;
    start = e + 1;
  }
  return out;
}

void write_contacts(H5File& f, const std::string& g, const ContactStateBlock& b) {
  f.group(g);
  f.attr(g, "law", b.law);
  f.attr(g, "fields", join(b.fields));
  f.write(g + "/first", b.first.data(), b.first.size());
  f.write(g + "/second", b.second.data(), b.second.size());
  f.write(g + "/state", b.values.data(), b.first.size(), std::max<size_t>(1, b.fields.size()));
}

ContactStateBlock read_contacts(const H5File& f, const std::string& g) {
  ContactStateBlock b;
  b.law = f.attr_string(g, "law");
  b.fields = split(f.attr_string(g, "fields"));
  b.first = f.read<uint32_t>(g + "/first");
  b.second = f.read<uint32_t>(g + "/second");
  b.values = f.read<double>(g + "/state");
  if (b.first.size() != b.second.size() || b.values.size() != b.first.size() * b.fields.size())
    throw H5Error(g + " has inconsistent sizes");
  return b;
}

}  // namespace

void save_state(const std::string& path, const Simulation& sim, const std::map<std::string, double>& progress,
                const ProgressArrays& arrays) {
  write_hdf5_whole(path, "the state", [&](H5File& f) {
    const Scene& s = sim.scene;
    const Particles& p = s.particles;
    const size_t n = p.size();
    f.attr("/", "rockdem_version", std::string(ROCKDEM_VERSION));
    f.attr("/", "time", s.time);
    f.attr("/", "step", double(s.step));
    f.attr("/", "dt", s.dt);
    f.attr("/", "thickness", s.thickness);
    f.attr("/", "seed", double(sim.seed));
    f.attr("/", "group_names", join(s.group_names));
    f.group("particles");
    f.write("particles/position", p.pos.data()->data(), n, 2);
    f.write("particles/velocity", p.vel.data()->data(), n, 2);
    f.write("particles/force", p.force.data()->data(), n, 2);
    f.write("particles/angle", p.angle.data(), n);
    f.write("particles/angular_velocity", p.omega.data(), n);
    f.write("particles/torque", p.torque.data(), n);
    f.write("particles/radius", p.radius.data(), n);
    f.write("particles/mass", p.mass.data(), n);
    f.write("particles/inertia", p.inertia.data(), n);
    f.write("particles/material", p.material.data(), n);
    f.write("particles/groups", p.groups.data(), n);
    f.write("particles/fixed", p.fixed.data(), n);
    if (std::any_of(p.grain.begin(), p.grain.end(), [](int32_t g) { return g >= 0; }))
      f.write("particles/grain", p.grain.data(), n);  // voronoi_grains' grain of each disc, -1 for none
    if (!s.clumps.empty()) {
      // Clumps: particles/clump names each member's clump (-1: a body of its own); clumps/ holds the bodies'
      // state, one row per clump, and their members in clump order (members of clump c: rows first[c] ..
      // first[c + 1] of members, offset and angle_offset).
      const Clumps& cl = s.clumps;
      const size_t nc = cl.size(), nm = cl.members.size();
      f.write("particles/clump", p.clump.data(), n);
      f.group("clumps");
      f.write("clumps/position", cl.pos.data()->data(), nc, 2);
      f.write("clumps/velocity", cl.vel.data()->data(), nc, 2);
      f.write("clumps/force", cl.force.data()->data(), nc, 2);
      f.write("clumps/angle", cl.angle.data(), nc);
      f.write("clumps/rotation", cl.rotation.data()->data(), nc, 2);
      f.write("clumps/angular_velocity", cl.omega.data(), nc);
      f.write("clumps/torque", cl.torque.data(), nc);
      f.write("clumps/mass", cl.mass.data(), nc);
      f.write("clumps/inertia", cl.inertia.data(), nc);
      f.write("clumps/fixed", cl.fixed.data(), nc);
      f.write("clumps/first", cl.first.data(), nc + 1);
      f.write("clumps/members", cl.members.data(), nm);
      f.write("clumps/offset", cl.offset.data()->data(), nm, 2);
      f.write("clumps/angle_offset", cl.angle_offset.data(), nm);
    }
    f.group("walls");
    std::vector<std::string> names;
    std::vector<double> ab, inward, vel, force, arc_radius;
    for (const Wall& w : s.walls) {
      names.push_back(w.name);
      ab.insert(ab.end(), {w.a.x(), w.a.y(), w.b.x(), w.b.y()});
      inward.insert(inward.end(), {w.inward.x(), w.inward.y()});
      vel.insert(vel.end(), {w.velocity.x(), w.velocity.y()});
      force.insert(force.end(), {w.force.x(), w.force.y()});
      arc_radius.push_back(w.arc_radius);
    }
    f.attr("walls", "names", join(names));
    f.write("walls/endpoints", ab.data(), s.walls.size(), 4);
    f.write("walls/inward_normal", inward.data(), s.walls.size(), 2);
    f.write("walls/velocity", vel.data(), s.walls.size(), 2);
    f.write("walls/force", force.data(), s.walls.size(), 2);
    f.write("walls/arc_radius", arc_radius.data(), s.walls.size());
    if (!s.flaws.empty()) {
      // The flaws: the crack analysis of a resumed run and of a loaded specimen needs their geometry.
      std::vector<std::string> flaw_names;
      std::vector<double> geometry;
      for (const Flaw& fl : s.flaws) {
        flaw_names.push_back(fl.name);
        geometry.insert(geometry.end(), {fl.centre.x(), fl.centre.y(), fl.length, fl.aperture, fl.angle, fl.closed ? 1.0 : 0.0});
      }
      f.group("flaws");
      f.attr("flaws", "names", join(flaw_names));
      f.attr("flaws", "columns", std::string("centre_x centre_y length aperture angle closed"));
      f.write("flaws/geometry", geometry.data(), s.flaws.size(), 6);
    }
    {
      // Bond breaks, one row each (events.csv holds the same table).
      const auto& ev = sim.events;
      std::vector<uint64_t> step;
      std::vector<uint32_t> pi, pj;
      std::vector<uint8_t> mode;
      std::vector<double> time, point, normal, fn, fs, mom, energy;
      for (const BondEvent& e : ev) {
        step.push_back(e.step);
        time.push_back(e.time);
        pi.push_back(e.i);
        pj.push_back(e.j);
        point.insert(point.end(), {e.point.x(), e.point.y()});
        normal.insert(normal.end(), {e.normal.x(), e.normal.y()});
        mode.push_back(uint8_t(e.mode));
        fn.push_back(e.fn);
        fs.push_back(e.fs);
        mom.push_back(e.moment);
        energy.push_back(e.energy);
      }
      f.group("events");
      f.attr("events", "modes", break_mode_legend());
      f.write("events/step", step.data(), ev.size());
      f.write("events/time", time.data(), ev.size());
      f.write("events/particle_i", pi.data(), ev.size());
      f.write("events/particle_j", pj.data(), ev.size());
      f.write("events/point", point.data(), ev.size(), 2);
      f.write("events/normal", normal.data(), ev.size(), 2);
      f.write("events/mode", mode.data(), ev.size());
      f.write("events/normal_force", fn.data(), ev.size());
      f.write("events/shear_force", fs.data(), ev.size());
      f.write("events/moment", mom.data(), ev.size());
      f.write("events/released_energy", energy.data(), ev.size());
    }
    if (!progress.empty()) {
      f.group("progress");
      std::string keys;
      for (const auto& [k, v] : progress) {
        f.attr("progress", k, v);
        keys += (keys.empty() ? "" : "\n") + k;
      }
      f.attr("progress", "keys", keys);
      std::string names;
      for (const auto& [k, v] : arrays) {
        f.write("progress/" + k, v.data(), v.size());
        names += (names.empty() ? "" : "\n") + k;
      }
      f.attr("progress", "arrays", names);
    }
    write_contacts(f, "contacts", sim.contacts->save(false));
    write_contacts(f, "wall_contacts", sim.contacts->save(true));
  });
}

void load_state(const std::string& path, Simulation& sim, std::string& note) {
  try {
    H5File f(path, false);
    Scene& s = sim.scene;
    Particles& p = s.particles;
    auto pos = f.read<double>("particles/position", 2);
    const size_t n = pos.size() / 2;
    p = Particles();
    p.resize(n);
    auto vec2 = [&](const std::string& name, std::vector<Vec2>& out) {
      auto raw = f.read<double>(name, 2);
      if (raw.size() != 2 * n) throw H5Error(name + " has the wrong length");
      for (size_t i = 0; i < n; ++i) out[i] = Vec2(raw[2 * i], raw[2 * i + 1]);
    };
    auto scalars = [&](const std::string& name, auto& out) {
      auto raw = f.read<typename std::decay_t<decltype(out)>::value_type>(name);
      if (raw.size() != n) throw H5Error(name + " has the wrong length");
      out = std::move(raw);
    };
    vec2("particles/position", p.pos);
    vec2("particles/velocity", p.vel);
    vec2("particles/force", p.force);
    scalars("particles/angle", p.angle);
    scalars("particles/angular_velocity", p.omega);
    scalars("particles/torque", p.torque);
    scalars("particles/radius", p.radius);
    scalars("particles/mass", p.mass);
    scalars("particles/inertia", p.inertia);
    scalars("particles/material", p.material);
    scalars("particles/groups", p.groups);
    scalars("particles/fixed", p.fixed);
    if (f.exists("particles/grain")) scalars("particles/grain", p.grain);
    s.clumps.clear();
    if (f.exists("clumps")) {
      scalars("particles/clump", p.clump);
      Clumps& cl = s.clumps;
      auto rows = [&](const std::string& name, size_t count, size_t width) {
        auto raw = f.read<double>(name, width);
        if (raw.size() != count * width) throw H5Error(name + " has the wrong length");
        return raw;
      };
      cl.first = f.read<uint32_t>("clumps/first");
      if (cl.first.empty() || cl.first.front() != 0) throw H5Error("clumps/first must start at 0");
      const size_t nc = cl.first.size() - 1;
      cl.members = f.read<uint32_t>("clumps/members");
      const size_t nm = cl.members.size();
      for (size_t c = 0; c < nc; ++c)
        if (cl.first[c + 1] <= cl.first[c] || cl.first[c + 1] > nm) throw H5Error("clumps/first is not increasing within members");
      if (cl.first.back() != nm) throw H5Error("clumps/first does not end at the member count");
      for (size_t c = 0; c < nc; ++c)
        for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k)
          if (cl.members[k] >= n || p.clump[cl.members[k]] != int32_t(c)) throw H5Error("clumps/members disagrees with particles/clump");
      auto to_vec2 = [](const std::vector<double>& raw) {
        std::vector<Vec2> out(raw.size() / 2);
        for (size_t k = 0; k < out.size(); ++k) out[k] = Vec2(raw[2 * k], raw[2 * k + 1]);
        return out;
      };
      cl.pos = to_vec2(rows("clumps/position", nc, 2));
      cl.vel = to_vec2(rows("clumps/velocity", nc, 2));
      cl.force = to_vec2(rows("clumps/force", nc, 2));
      cl.angle = rows("clumps/angle", nc, 1);
      if (f.exists("clumps/rotation")) {
        cl.rotation = to_vec2(rows("clumps/rotation", nc, 2));
      } else {  // written before the rotation was kept apart from the angle
        cl.rotation.resize(nc);
        for (size_t c = 0; c < nc; ++c) cl.rotation[c] = Vec2(std::cos(cl.angle[c]), std::sin(cl.angle[c]));
      }
      cl.omega = rows("clumps/angular_velocity", nc, 1);
      cl.torque = rows("clumps/torque", nc, 1);
      cl.mass = rows("clumps/mass", nc, 1);
      cl.inertia = rows("clumps/inertia", nc, 1);
      for (size_t c = 0; c < nc; ++c)
        if (!(cl.mass[c] > 0) || !(cl.inertia[c] > 0)) throw H5Error("clumps/mass and clumps/inertia must be positive");
      cl.fixed = f.read<uint8_t>("clumps/fixed");
      if (cl.fixed.size() != nc) throw H5Error("clumps/fixed has the wrong length");
      cl.offset = to_vec2(rows("clumps/offset", nm, 2));
      cl.angle_offset = rows("clumps/angle_offset", nm, 1);
      size_t members = 0;
      for (int32_t c : p.clump) members += c >= 0;
      if (members != nm) throw H5Error("particles/clump names members that clumps/members lacks");
      cl.refresh(p);
    }
    s.time = f.attr_double("/", "time");
    s.step = uint64_t(f.attr_double("/", "step"));
    s.dt = f.attr_double("/", "dt");
    s.group_names = split(f.attr_string("/", "group_names"));
    auto names = split(f.attr_string("walls", "names"));
    auto ab = f.read<double>("walls/endpoints");
    auto inward = f.read<double>("walls/inward_normal");
    auto vel = f.read<double>("walls/velocity");
    auto force = f.read<double>("walls/force");
    // A file written before walls could be arcs has no radii: its walls are straight.
    const auto arc_radius = f.exists("walls/arc_radius") ? f.read<double>("walls/arc_radius") : std::vector<double>(names.size(), 0.0);
    if (ab.size() != 4 * names.size() || inward.size() != 2 * names.size() || arc_radius.size() != names.size())
      throw H5Error("walls are inconsistent");
    s.walls.assign(names.size(), Wall{});
    for (size_t w = 0; w < names.size(); ++w) {
      Wall& wall = s.walls[w];
      wall.name = names[w];
      wall.a = Vec2(ab[4 * w], ab[4 * w + 1]);
      wall.b = Vec2(ab[4 * w + 2], ab[4 * w + 3]);
      wall.inward = Vec2(inward[2 * w], inward[2 * w + 1]);
      wall.velocity = Vec2(vel[2 * w], vel[2 * w + 1]);
      wall.force = Vec2(force[2 * w], force[2 * w + 1]);
      wall.arc_radius = arc_radius[w];
      // An arc must pass through its end points: a radius under half the chord (or not a number) has no circle.
      const double r = wall.arc_radius, half_chord = 0.5 * (wall.b - wall.a).norm();
      if (r != 0 && !(std::isfinite(r) && r >= half_chord * (1 - 1e-12)))
        throw H5Error("walls/arc_radius: wall '" + wall.name + "' has radius " + std::to_string(r) +
                      ", not 0 (straight) nor at least half its chord (" + std::to_string(half_chord) + ")");
    }
    s.flaws.clear();
    if (f.exists("flaws")) {
      auto flaw_names = split(f.attr_string("flaws", "names"));
      auto geometry = f.read<double>("flaws/geometry");
      if (geometry.size() != 6 * flaw_names.size()) throw H5Error("flaws are inconsistent");
      for (size_t k = 0; k < flaw_names.size(); ++k) {
        const double* g = &geometry[6 * k];
        s.flaws.push_back({flaw_names[k], Vec2(g[0], g[1]), g[2], g[3], g[4], g[5] != 0});
      }
    }
    sim.events.clear();
    if (f.exists("events")) {
      auto step = f.read<uint64_t>("events/step");
      auto time = f.read<double>("events/time");
      auto pi = f.read<uint32_t>("events/particle_i");
      auto pj = f.read<uint32_t>("events/particle_j");
      auto point = f.read<double>("events/point");
      auto normal = f.read<double>("events/normal");
      auto mode = f.read<uint8_t>("events/mode");
      auto fn = f.read<double>("events/normal_force");
      auto fs = f.read<double>("events/shear_force");
      auto mom = f.read<double>("events/moment");
      auto energy = f.read<double>("events/released_energy");
      const size_t ne = step.size();
      if (time.size() != ne || pi.size() != ne || point.size() != 2 * ne || mode.size() != ne || mom.size() != ne ||
          energy.size() != ne)
        throw H5Error("events are inconsistent");
      for (size_t k = 0; k < ne; ++k)
        sim.events.push_back({step[k], time[k], pi[k], pj[k], Vec2(point[2 * k], point[2 * k + 1]),
                              Vec2(normal[2 * k], normal[2 * k + 1]), BreakMode(mode[k]), fn[k], fs[k], mom[k],
                              energy[k]});
    }
    for (const char* g : {"contacts", "wall_contacts"}) {
      ContactStateBlock b = read_contacts(f, g);
      if (b.law == sim.contacts->law_name()) {
        sim.contacts->load(b, std::string(g) == "wall_contacts");
      } else {
        note = "contact state saved with law '" + b.law + "' is not used by law '" + sim.contacts->law_name() +
               "': contacts start fresh";
      }
    }
    if (s.thickness != f.attr_double("/", "thickness"))
      note += (note.empty() ? "" : "; ") + std::string("thickness differs from the saved specimen's");
  } catch (const H5Error& e) {
    throw ConfigError(path + ": not a readable rockdem state file: " + e.what());
  }
}

std::vector<std::string> read_wall_names(const std::string& path) {
  try {
    H5File f(path, false);
    f.read<double>("particles/position", 2);
    return split(f.attr_string("walls", "names"));
  } catch (const H5Error& e) {
    throw ConfigError(path + ": not a readable rockdem state file: " + e.what());
  }
}

std::map<std::string, double> read_progress(const std::string& path) {
  try {
    H5File f(path, false);
    std::map<std::string, double> out;
    if (!f.exists("progress")) return out;
    for (const auto& k : split(f.attr_string("progress", "keys"))) out[k] = f.attr_double("progress", k);
    return out;
  } catch (const H5Error& e) {
    throw ConfigError(path + ": not a readable rockdem checkpoint: " + e.what());
  }
}

ProgressArrays read_progress_arrays(const std::string& path) {
  try {
    H5File f(path, false);
    ProgressArrays out;
    if (!f.exists("progress")) return out;
    for (const auto& k : split(f.attr_string("progress", "arrays"))) out[k] = f.read<double>("progress/" + k);
    return out;
  } catch (const H5Error& e) {
    throw ConfigError(path + ": not a readable rockdem checkpoint: " + e.what());
  }
}

std::vector<std::string> read_group_names(const std::string& path) {
  try {
    H5File f(path, false);
    return split(f.attr_string("/", "group_names"));
  } catch (const H5Error& e) {
    throw ConfigError(path + ": not a readable rockdem state file: " + e.what());
  }
}

}  // namespace rockdem
