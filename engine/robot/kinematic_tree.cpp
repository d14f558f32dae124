#include "engine/robot/kinematic_tree.h"

#include <algorithm>
#include <map>
#include <set>

namespace griplab::engine {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string joint_list(const std::vector<JointEdge>& edges, const std::vector<int>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out += (i ? ", " : "") + quoted(edges[static_cast<std::size_t>(ids[i])].joint);
  }
  return out;
}

/// Joints naming links that do not exist, and links that are their own parent.
void check_endpoints(const std::set<std::string>& known, const std::vector<JointEdge>& edges,
                     std::vector<std::string>& problems) {
  for (const JointEdge& e : edges) {
    for (const auto& [role, link] :
         {std::pair{"parent", &e.parent_link}, std::pair{"child", &e.child_link}}) {
      if (!known.count(*link)) {
        problems.push_back("joint " + quoted(e.joint) + " names " + role + " link " +
                           quoted(*link) + ", which is not defined");
      }
    }
    if (e.parent_link == e.child_link) {
      problems.push_back("joint " + quoted(e.joint) + " joins link " + quoted(e.child_link) +
                         " to itself (a kinematic loop)");
    }
  }
}

}  // namespace

std::vector<std::string> order_kinematic_tree(const std::vector<std::string>& links,
                                              const std::vector<JointEdge>& edges,
                                              TreeOrder& order) {
  std::vector<std::string> problems;
  const std::set<std::string> known(links.begin(), links.end());
  check_endpoints(known, edges, problems);
  if (!problems.empty()) return problems;

  std::map<std::string, std::vector<int>> parents_of;   // child -> parent joints
  std::map<std::string, std::vector<int>> children_of;  // parent -> child joints, file order
  for (int j = 0; j < static_cast<int>(edges.size()); ++j) {
    const JointEdge& e = edges[static_cast<std::size_t>(j)];
    parents_of[e.child_link].push_back(j);
    children_of[e.parent_link].push_back(j);
  }
  std::vector<std::string> roots;
  for (const std::string& link : links) {
    const auto it = parents_of.find(link);
    if (it == parents_of.end()) {
      roots.push_back(link);
    } else if (it->second.size() > 1) {
      problems.push_back("link " + quoted(link) + " has " + std::to_string(it->second.size()) +
                         " parent joints (" + joint_list(edges, it->second) +
                         "): the joints form a kinematic loop, a URDF must be a tree");
    }
  }
  if (roots.empty()) {
    std::vector<int> all(edges.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    problems.push_back("every link has a parent joint, so there is no root link: the joints (" +
                       joint_list(edges, all) + ") form a kinematic loop");
  } else if (roots.size() > 1) {
    std::string names;
    for (std::size_t i = 0; i < roots.size(); ++i) names += (i ? ", " : "") + quoted(roots[i]);
    problems.push_back("links " + names +
                       " have no parent joint: a URDF has one root link, the others must be "
                       "joined to it");
  }
  if (!problems.empty()) return problems;

  // Depth-first, children in file order: parent before child.
  order = TreeOrder{};
  order.root_link = roots.front();
  std::set<std::string> visited;
  std::vector<std::pair<std::string, int>> stack{{order.root_link, -1}};
  while (!stack.empty()) {
    auto [link, joint] = stack.back();
    stack.pop_back();
    if (!visited.insert(link).second) continue;
    order.links.push_back(link);
    if (joint >= 0) order.joints.push_back(joint);
    const auto it = children_of.find(link);
    if (it == children_of.end()) continue;
    for (auto c = it->second.rbegin(); c != it->second.rend(); ++c) {
      stack.emplace_back(edges[static_cast<std::size_t>(*c)].child_link, *c);
    }
  }
  for (const std::string& link : links) {
    if (!visited.count(link)) {
      problems.push_back("link " + quoted(link) + " is not reachable from the root link " +
                         quoted(order.root_link) +
                         ": its joints form a kinematic loop detached from the tree");
    }
  }
  return problems;
}

}  // namespace griplab::engine
