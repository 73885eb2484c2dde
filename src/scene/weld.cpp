// Seam welding (see weld.hpp): a sweep along x finds the pairs of candidate vertices closer
// than the tolerance, union-find groups them, and each group gets its first member's
// position and, per member, the average of the group's normals that agree with its own.
#include "scene/weld.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <numeric>
#include <vector>

namespace phong {
namespace {

// Union-find over positions in the candidate list; the root is always the smallest slot, so
// that the position kept for a group does not depend on the order pairs were found in.
class Groups {
  public:
    explicit Groups(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
    std::size_t root(std::size_t i) {
        while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
        return i;
    }
    void join(std::size_t a, std::size_t b) {
        a = root(a);
        b = root(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

  private:
    std::vector<std::size_t> parent_;
};

// Slots (into `candidates`) of every group with more than one member, each group in slot order.
std::vector<std::vector<std::size_t>> coincidentGroups(const Mesh& mesh, std::span<const std::uint32_t> candidates,
                                                       float tolerance) {
    std::vector<std::size_t> byX(candidates.size());
    std::iota(byX.begin(), byX.end(), std::size_t{0});
    auto x = [&](std::size_t slot) { return mesh.positions[candidates[slot]].x; };
    std::sort(byX.begin(), byX.end(), [&](std::size_t a, std::size_t b) { return x(a) < x(b); });

    Groups groups(candidates.size());
    const float tolerance2 = tolerance * tolerance;
    for (std::size_t i = 0; i < byX.size(); ++i) {
        const glm::vec3 p = mesh.positions[candidates[byX[i]]];
        for (std::size_t j = i + 1; j < byX.size() && x(byX[j]) - p.x <= tolerance; ++j) {
            const glm::vec3 d = mesh.positions[candidates[byX[j]]] - p;
            if (glm::dot(d, d) <= tolerance2) groups.join(byX[i], byX[j]);
        }
    }

    std::vector<std::vector<std::size_t>> members(candidates.size());
    for (std::size_t slot = 0; slot < candidates.size(); ++slot) members[groups.root(slot)].push_back(slot);
    std::erase_if(members, [](const auto& group) { return group.size() < 2; });
    return members;
}

} // namespace

std::size_t weldCoincidentVertices(Mesh& mesh, std::span<const std::uint32_t> candidates, WeldOptions options) {
    std::size_t moved = 0;
    for (const auto& group : coincidentGroups(mesh, candidates, options.tolerance)) {
        const glm::vec3 kept = mesh.positions[candidates[group.front()]];
        std::vector<glm::vec3> before;
        for (std::size_t slot : group) {
            glm::vec3& p = mesh.positions[candidates[slot]];
            moved += (p != kept) ? 1 : 0;
            p = kept;
            before.push_back(mesh.normals[candidates[slot]]);
        }
        // Summed in group order for every member, so members that agree with the same set of
        // neighbours get bit-identical normals.
        for (std::size_t m = 0; m < group.size(); ++m) {
            glm::vec3 sum{0.0f};
            for (const glm::vec3& n : before)
                if (glm::dot(before[m], n) >= options.smoothCos) sum += n;
            mesh.normals[candidates[group[m]]] = glm::normalize(sum); // includes before[m] itself: never zero
        }
    }
    return moved;
}

} // namespace phong
