#pragma once
// The discs of a run: flat arrays indexed by slot (hot loops touch these).
// Ids are stable and never reused; slots are not stable (removal moves the last disc into the hole).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crushbox {

struct Disc {
    std::int64_t id = -1;
    double x = 0, y = 0;     // m, centre
    double radius = 0;       // m
    double vx = 0, vy = 0;   // m/s
    double omega = 0;        // rad/s, counter-clockwise
    int generation = 0;      // 0 original, parent + 1 for a fragment
};

struct Particles {
    std::vector<std::int64_t> id;
    std::vector<double> x, y;        // m
    std::vector<double> radius;      // m
    std::vector<double> vx, vy;      // m/s
    std::vector<double> omega;       // rad/s
    std::vector<int> generation;
    std::int64_t next_id = 0;        // the id the next new disc gets
    std::vector<std::int64_t> slot_of_id;   // indexed by id; -1 once the disc is gone

    std::size_t size() const { return id.size(); }

    // Appends a disc; a negative d.id takes next_id. Returns the slot.
    std::size_t add(Disc d)
    {
        if (d.id < 0) d.id = next_id;
        if (d.id >= next_id) next_id = d.id + 1;
        id.push_back(d.id);
        x.push_back(d.x);
        y.push_back(d.y);
        radius.push_back(d.radius);
        vx.push_back(d.vx);
        vy.push_back(d.vy);
        omega.push_back(d.omega);
        generation.push_back(d.generation);
        if (std::size_t(d.id) >= slot_of_id.size()) slot_of_id.resize(d.id + 1, -1);
        slot_of_id[d.id] = std::int64_t(id.size() - 1);
        return id.size() - 1;
    }

    Disc get(std::size_t slot) const
    {
        return Disc{id[slot], x[slot], y[slot], radius[slot], vx[slot], vy[slot], omega[slot], generation[slot]};
    }

    // Removes the disc in `slot` by moving the last disc into it.
    void remove_slot(std::size_t slot)
    {
        const std::size_t last = size() - 1;
        slot_of_id[id[slot]] = -1;
        if (slot != last) slot_of_id[id[last]] = std::int64_t(slot);
        auto move = [&](auto& v) { v[slot] = v[last]; v.pop_back(); };
        move(id); move(x); move(y); move(radius); move(vx); move(vy); move(omega); move(generation);
    }
};

} // namespace crushbox
