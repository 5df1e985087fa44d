// Greedy best-first search with FF, A* with h_max; a flat state pool with open-addressing hashing.
#include "proxnav/pddl/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <queue>

namespace proxnav::pddl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Delete-relaxation heuristics over the task's actions plus one pseudo action per goal disjunct
/// (cost 0) that adds an artificial goal fact. Buffers are reused between evaluations.
class RelaxedHeuristic {
 public:
  RelaxedHeuristic(const Task& task, const Goal& goal, bool unit_cost) {
    nf_ = task.num_facts();
    goal_fact_ = static_cast<int>(nf_);
    const auto& acts = task.actions();
    for (const auto& a : acts) {
      pre_.push_back(a.pre.pos);
      add_.push_back(a.effect.add);
      cost_.push_back(unit_cost ? 1.0 : a.search_cost);
    }
    num_real_ = acts.size();
    for (const auto& c : goal.disjuncts) {
      pre_.push_back(c.pos);
      add_.push_back({goal_fact_});
      cost_.push_back(0.0);
    }
    ops_of_fact_.assign(nf_ + 1, {});
    for (std::size_t o = 0; o < pre_.size(); ++o) {
      for (int f : pre_[o]) ops_of_fact_[f].push_back(static_cast<int>(o));
      if (pre_[o].empty()) no_pre_.push_back(static_cast<int>(o));
    }
    fcost_.resize(nf_ + 1);
    supporter_.resize(nf_ + 1);
    unsat_.resize(pre_.size());
    oval_.resize(pre_.size());
    marked_.resize(pre_.size());
  }

  /// h_max (max = true) or h_add; fills best supporters. Returns the artificial goal's cost.
  double propagate(const State& s, bool max) {
    std::fill(fcost_.begin(), fcost_.end(), kInf);
    std::fill(supporter_.begin(), supporter_.end(), -1);
    for (std::size_t o = 0; o < pre_.size(); ++o) {
      unsat_[o] = static_cast<int>(pre_[o].size());
      oval_[o] = 0.0;
    }
    heap_.clear();
    auto push = [&](int f, double c, int sup) {
      if (c < fcost_[f]) {
        fcost_[f] = c;
        supporter_[f] = sup;
        heap_.push_back({c, f});
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    };
    for (std::size_t f = 0; f < nf_; ++f)
      if (s.holds(static_cast<int>(f))) push(static_cast<int>(f), 0.0, -1);
    auto fire = [&](int o) {
      const double c = oval_[o] + cost_[o];
      for (int g : add_[o]) push(g, c, o);
    };
    for (int o : no_pre_) fire(o);
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const auto [c, f] = heap_.back();
      heap_.pop_back();
      if (c > fcost_[f]) continue;
      if (f == goal_fact_) return c;
      for (int o : ops_of_fact_[f]) {
        oval_[o] = max ? std::max(oval_[o], c) : oval_[o] + c;
        if (--unsat_[o] == 0) fire(o);
      }
    }
    return kInf;
  }

  /// FF: size (or cost) of a relaxed plan extracted from h_add best supporters. With `helpful`,
  /// also collects the relaxed plan's actions applicable in `s` (FF's helpful actions).
  double ff(const State& s, std::vector<int>* helpful = nullptr) {
    if (helpful) helpful->clear();
    if (propagate(s, false) == kInf) return kInf;
    std::fill(marked_.begin(), marked_.end(), 0);
    double h = 0.0;
    stack_.assign(1, goal_fact_);
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      const int o = supporter_[f];
      if (o < 0 || marked_[o]) continue;
      marked_[o] = 1;
      if (static_cast<std::size_t>(o) < num_real_) {
        h += std::max(cost_[o], 1.0);
        if (helpful && oval_[o] == 0.0) helpful->push_back(o);  // all preconditions hold in s
      }
      for (int p : pre_[o]) stack_.push_back(p);
    }
    return h;
  }

 private:
  std::size_t nf_ = 0, num_real_ = 0;
  int goal_fact_ = 0;
  std::vector<std::vector<int>> pre_, add_, ops_of_fact_;
  std::vector<double> cost_, fcost_, oval_;
  std::vector<int> supporter_, unsat_, no_pre_, stack_;
  std::vector<char> marked_;
  std::vector<std::pair<double, int>> heap_;
};

/// States stored contiguously (W words each) with an open-addressing hash set of state ids.
class StatePool {
 public:
  explicit StatePool(std::size_t words) : w_(words), slots_(1024, -1) {}
  std::size_t size() const { return count_; }
  const std::uint64_t* get(int id) const { return data_.data() + static_cast<std::size_t>(id) * w_; }

  /// Returns {id, inserted}.
  std::pair<int, bool> insert(const std::uint64_t* s) {
    if ((count_ + 1) * 2 > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(s) & mask;; i = (i + 1) & mask) {
      const int id = slots_[i];
      if (id < 0) {
        const int nid = static_cast<int>(count_++);
        data_.insert(data_.end(), s, s + w_);
        slots_[i] = nid;
        return {nid, true};
      }
      if (std::equal(s, s + w_, get(id))) return {id, false};
    }
  }

 private:
  std::size_t hash(const std::uint64_t* s) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t k = 0; k < w_; ++k) {
      h ^= s[k] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return static_cast<std::size_t>(h ^ (h >> 33));
  }
  void grow() {
    std::vector<int> old(slots_.size() * 2, -1);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (int id : old) {
      if (id < 0) continue;
      std::size_t i = hash(get(id)) & mask;
      while (slots_[i] >= 0) i = (i + 1) & mask;
      slots_[i] = id;
    }
  }
  std::size_t w_;
  std::vector<std::uint64_t> data_;
  std::vector<int> slots_;
  std::size_t count_ = 0;
};

bool applicable(const GroundAction& a, const std::uint64_t* s) {
  for (int f : a.pre.pos)
    if (!((s[f >> 6] >> (f & 63)) & 1u)) return false;
  for (int f : a.pre.neg)
    if ((s[f >> 6] >> (f & 63)) & 1u) return false;
  return true;
}

bool goal_holds(const Goal& goal, const std::uint64_t* s) {
  for (const auto& c : goal.disjuncts) {
    bool ok = true;
    for (int f : c.pos)
      if (!((s[f >> 6] >> (f & 63)) & 1u)) { ok = false; break; }
    if (!ok) continue;
    for (int f : c.neg)
      if ((s[f >> 6] >> (f & 63)) & 1u) { ok = false; break; }
    if (ok) return true;
  }
  return false;
}

struct Node {
  int parent;
  int op;
  double g;
  bool closed;
};

struct OpenEntry {
  double f, h;
  std::uint64_t seq;
  int id;
  double g;
  // Min-heap order: lower f, then lower h, then earlier insertion (deterministic).
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return seq > o.seq;
  }
};

}  // namespace

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::Timeout: return "timeout";
    case SearchStatus::LimitReached: return "limit";
  }
  return "?";
}

std::string simulate(const Task& task, const State& start, const Goal& goal, const std::vector<int>& ops) {
  State s = start;
  auto unmet = [&](const Conjunction& c) -> std::string {
    for (FactId f : c.pos)
      if (!s.holds(f)) return task.fact_name(f) + " is false";
    for (FactId f : c.neg)
      if (s.holds(f)) return task.fact_name(f) + " is true, must be false";
    return {};
  };
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const GroundAction& a = task.actions()[ops[k]];
    const std::string step = "step " + std::to_string(k + 1) + " " + task.action_name(ops[k]) + ": ";
    std::string why = unmet(a.at_start);
    if (why.empty()) why = unmet(a.over_all);
    if (!why.empty()) return step + "at start: " + why;
    apply(a.start_effect, s);
    why = unmet(a.over_all);
    if (why.empty()) why = unmet(a.at_end);
    if (!why.empty()) return step + "at end: " + why;
    apply(a.end_effect, s);
  }
  if (!goal.satisfied_by(s)) return "goal not reached";
  return {};
}

SearchResult search(const Task& task, const State& start, const Goal& goal, const SearchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  SearchResult r;
  auto finish = [&](SearchStatus st, std::string reason) {
    r.status = st;
    r.reason = std::move(reason);
    r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  if (goal.disjuncts.empty()) return finish(SearchStatus::Unsolvable, "goal can never be reached (no reachable fact satisfies it)");
  const bool optimal = options.mode == SearchMode::Optimal;
  const auto limit = deadline_after(t0, options.timeout_s);
  const bool has_deadline = limit.has_value();
  const auto deadline = limit.value_or(t0);
  RelaxedHeuristic heur(task, goal, !optimal);
  const std::size_t words = start.words().size();
  StatePool pool(words);
  std::vector<Node> nodes;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  std::uint64_t seq = 0;
  const auto& acts = task.actions();
  std::vector<std::uint64_t> scratch(words);
  State tmp(task.num_facts());

  auto evaluate = [&](const std::uint64_t* s) {
    std::copy(s, s + words, tmp.words().begin());
    return optimal ? heur.propagate(tmp, true) : heur.ff(tmp);
  };
  auto extract = [&](int id) {
    std::vector<int> plan;
    for (int k = id; nodes[k].parent >= 0; k = nodes[k].parent) plan.push_back(nodes[k].op);
    std::reverse(plan.begin(), plan.end());
    r.plan = plan;
    r.cost = nodes[id].g;
    std::string why = simulate(task, start, goal, plan);
    if (!why.empty()) return finish(SearchStatus::LimitReached, "internal error: plan failed simulation: " + why);
    return finish(SearchStatus::Solved, {});
  };

  const auto [root, inserted] = pool.insert(start.words().data());
  (void)inserted;
  nodes.push_back({-1, -1, 0.0, false});
  if (goal_holds(goal, pool.get(root))) return extract(root);
  const double h0 = evaluate(pool.get(root));
  if (h0 == kInf) return finish(SearchStatus::Unsolvable, "goal not reachable even when ignoring delete effects");
  open.push({h0, h0, seq++, root, 0.0});
  // Greedy mode keeps a second open list with the states reached by helpful actions and prefers
  // it for a while after every heuristic improvement (the "boosted dual queue" of Fast Downward).
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> pref_open;
  std::vector<int> helpful;
  std::vector<char> is_helpful(acts.size(), 0);
  double best_h = h0;
  int boost = 0;
  bool take_pref = false;

  while (!open.empty() || !pref_open.empty()) {
    bool from_pref = !optimal && !pref_open.empty() && (boost > 0 || take_pref || open.empty());
    take_pref = !take_pref;
    auto& q = from_pref ? pref_open : open;
    if (q.empty()) continue;
    if (from_pref && boost > 0) --boost;
    const OpenEntry e = q.top();
    q.pop();
    Node& n = nodes[e.id];
    if (n.closed || e.g > n.g) continue;
    if (!optimal) {
      for (int o : helpful) is_helpful[o] = 0;
      std::copy(pool.get(e.id), pool.get(e.id) + words, tmp.words().begin());
      heur.ff(tmp, &helpful);
      for (int o : helpful) is_helpful[o] = 1;
      if (e.h < best_h) {
        best_h = e.h;
        boost += 1000;
      }
    }
    if (optimal && goal_holds(goal, pool.get(e.id))) return extract(e.id);
    n.closed = true;
    ++r.expanded;
    // The clock is read per expanded and per generated state (about 20 ns, against a heuristic
    // evaluation of microseconds to milliseconds): until session 24 it was read every 32
    // expansions or 1 024 generated states, and with 216 000 ground actions those 1 024 FF
    // evaluations took seconds, so `--timeout 3` ran 18 s.
    if (has_deadline && Clock::now() > deadline)
      return finish(SearchStatus::Timeout, "timeout after " + std::to_string(options.timeout_s) + " s");
    const double g = n.g;
    for (std::size_t o = 0; o < acts.size(); ++o) {
      const std::uint64_t* s = pool.get(e.id);
      if (!applicable(acts[o], s)) continue;
      std::copy(s, s + words, scratch.begin());
      for (int f : acts[o].effect.del) scratch[f >> 6] &= ~(std::uint64_t{1} << (f & 63));
      for (int f : acts[o].effect.add) scratch[f >> 6] |= std::uint64_t{1} << (f & 63);
      const double ng = g + acts[o].search_cost;
      const auto [id, fresh] = pool.insert(scratch.data());
      ++r.generated;
      if (fresh) {
        nodes.push_back({e.id, static_cast<int>(o), ng, false});
        if (pool.size() > options.max_states)
          return finish(SearchStatus::LimitReached, "more than " + std::to_string(options.max_states) + " states stored");
        if (!optimal && goal_holds(goal, pool.get(id))) return extract(id);
        const double h = evaluate(pool.get(id));
        if (h == kInf) {
          nodes[id].closed = true;  // dead end: provably no plan from here
          continue;
        }
        open.push({optimal ? ng + h : h, h, seq++, id, ng});
        if (!optimal && is_helpful[o]) pref_open.push({h, h, seq++, id, ng});
      } else if (optimal && ng < nodes[id].g) {
        // Cheaper path to a known state (h_max is consistent, so closed states are never improved;
        // still handled for safety by reopening).
        nodes[id].parent = e.id;
        nodes[id].op = static_cast<int>(o);
        nodes[id].g = ng;
        nodes[id].closed = false;
        const double h = evaluate(pool.get(id));
        open.push({ng + h, h, seq++, id, ng});
      }
      if (has_deadline && Clock::now() > deadline)
        return finish(SearchStatus::Timeout, "timeout after " + std::to_string(options.timeout_s) + " s");
    }
  }
  return finish(SearchStatus::Unsolvable, "reachable state space exhausted without reaching the goal");
}

}  // namespace proxnav::pddl
