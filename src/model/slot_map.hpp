#pragma once
// Stable ids over packed slots: the one way a disc's place in flat arrays is kept. A disc keeps its
// id for life (ids are never reused); its slot is its index in every per-disc array, and a removal
// moves the last disc into the hole, so the arrays stay packed. Whoever holds per-slot arrays beside
// a SlotMap moves them with `fill_hole` after each `remove`, and so stays in the map's order. The run's
// Particles and the soft solver each hold one, changed by the same calls in the same order
// (docs/code-layout.md, "One disc, one slot").
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crushbox {

class SlotMap {
public:
    std::size_t size() const { return id_of_slot_.size(); }
    // the slot of `id`; -1 for an id never added or removed since
    std::int64_t slot_of(std::int64_t id) const
    {
        return id >= 0 && id < std::int64_t(slot_of_id_.size()) ? slot_of_id_[std::size_t(id)] : -1;
    }
    bool contains(std::int64_t id) const { return slot_of(id) >= 0; }
    std::int64_t id_of(std::size_t slot) const { return id_of_slot_[slot]; }
    // every id, by slot
    const std::vector<std::int64_t>& ids() const { return id_of_slot_; }

    // appends `id` (not present): its slot is the last
    std::size_t add(std::int64_t id)
    {
        assert(id >= 0 && !contains(id));
        if (std::size_t(id) >= slot_of_id_.size()) slot_of_id_.resize(std::size_t(id) + 1, -1);
        slot_of_id_[std::size_t(id)] = std::int64_t(id_of_slot_.size());
        id_of_slot_.push_back(id);
        return id_of_slot_.size() - 1;
    }

    // removes `id` (present): the last slot's disc moves into its slot, which is returned, the hole
    // the caller's per-slot arrays fill with `fill_hole`
    std::size_t remove(std::int64_t id)
    {
        const std::size_t hole = std::size_t(slot_of(id)), last = size() - 1;
        assert(contains(id));
        slot_of_id_[std::size_t(id)] = -1;
        if (hole != last) slot_of_id_[std::size_t(id_of_slot_[last])] = std::int64_t(hole);
        fill_hole(id_of_slot_, hole);
        return hole;
    }

    bool operator==(const SlotMap& o) const { return id_of_slot_ == o.id_of_slot_; }

    // a per-slot array after `remove` returned `hole`: the last entry moves into the hole
    template <class T> static void fill_hole(std::vector<T>& v, std::size_t hole)
    {
        if (hole + 1 != v.size()) v[hole] = std::move(v.back());
        v.pop_back();
    }

private:
    std::vector<std::int64_t> id_of_slot_;
    std::vector<std::int64_t> slot_of_id_;   // by id; -1 once removed
};

} // namespace crushbox
