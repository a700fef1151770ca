#pragma once
// The discs of a run: flat arrays indexed by slot (hot loops touch these), in the order of their
// SlotMap (ids stable and never reused; a removal moves the last disc into the hole).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/slot_map.hpp"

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
    SlotMap slots;                   // id <-> slot
    std::vector<double> x, y;        // m
    std::vector<double> radius;      // m
    std::vector<double> vx, vy;      // m/s
    std::vector<double> omega;       // rad/s
    std::vector<int> generation;
    std::int64_t next_id = 0;        // the id the next new disc gets

    std::size_t size() const { return slots.size(); }
    std::int64_t id_of(std::size_t slot) const { return slots.id_of(slot); }
    const std::vector<std::int64_t>& ids() const { return slots.ids(); }
    std::int64_t slot_of(std::int64_t id) const { return slots.slot_of(id); }

    // Appends a disc; a negative d.id takes next_id. Returns the slot.
    std::size_t add(Disc d)
    {
        if (d.id < 0) d.id = next_id;
        if (d.id >= next_id) next_id = d.id + 1;
        slots.add(d.id);
        x.push_back(d.x);
        y.push_back(d.y);
        radius.push_back(d.radius);
        vx.push_back(d.vx);
        vy.push_back(d.vy);
        omega.push_back(d.omega);
        generation.push_back(d.generation);
        return size() - 1;
    }

    Disc get(std::size_t slot) const
    {
        return Disc{id_of(slot), x[slot], y[slot], radius[slot], vx[slot], vy[slot], omega[slot], generation[slot]};
    }

    // Removes disc `id`: the last disc moves into its slot.
    void remove(std::int64_t id)
    {
        const std::size_t hole = slots.remove(id);
        for (auto* v : {&x, &y, &radius, &vx, &vy, &omega}) SlotMap::fill_hole(*v, hole);
        SlotMap::fill_hole(generation, hole);
    }
};

} // namespace crushbox
