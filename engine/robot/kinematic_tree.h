#pragma once
// The tree a robot's joints must form: every joint joins two existing links, every link but
// one (the root) has exactly one parent joint, and every link is reachable from the root (no
// kinematic loop). Pure graph code on names, shared by the URDF loader and its tests.

#include <string>
#include <vector>

namespace griplab::engine {

struct JointEdge {
  std::string joint;
  std::string parent_link;
  std::string child_link;
};

struct TreeOrder {
  std::string root_link;
  /// Link names, parent before child; siblings in the order of their joints in `edges`.
  std::vector<std::string> links;
  /// Indices into `edges`: joints[i] is the parent joint of links[i + 1].
  std::vector<int> joints;
};

/// Orders the tree, or returns every problem found: a joint naming a missing link, a link
/// with two or more parent joints (each named), no root or several roots, links that the
/// root does not reach (a loop, with its joints named), a link that is its own parent.
/// On problems, `order` is left unspecified.
[[nodiscard]] std::vector<std::string> order_kinematic_tree(const std::vector<std::string>& links,
                                                            const std::vector<JointEdge>& edges,
                                                            TreeOrder& order);

}  // namespace griplab::engine
