#include "voxflow/graph/network.h"

#include <algorithm>
#include <cctype>
#include <unordered_set>

namespace voxflow {
namespace {

bool isValidId(std::string_view id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

template <class T>
void erase(std::vector<T*>& v, T* x) {
  v.erase(std::remove(v.begin(), v.end(), x), v.end());
}

}  // namespace

std::optional<std::pair<std::string, std::string>> splitPath(std::string_view path) {
  auto dot = path.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == path.size()) return std::nullopt;
  return std::make_pair(std::string(path.substr(0, dot)), std::string(path.substr(dot + 1)));
}

Network::~Network() {
  // Drop connections first so no processor outlives a pointer into another.
  for (auto& p : processors_) {
    for (auto* in : p->inports_) in->connections_.clear();
    for (auto* out : p->outports_) out->connections_.clear();
    p->network_ = nullptr;
  }
}

std::string Network::uniqueId(std::string_view base) const {
  std::string stem;
  for (unsigned char c : base) {
    if (std::isalnum(c) || c == '_' || c == '-') stem += static_cast<char>(std::tolower(c));
  }
  if (stem.empty()) stem = "processor";
  if (!find(stem)) return stem;
  for (int i = 2;; ++i) {
    auto candidate = stem + std::to_string(i);
    if (!find(candidate)) return candidate;
  }
}

Processor& Network::add(std::unique_ptr<Processor> processor, std::string id) {
  if (!processor) throw NetworkError("cannot add a null processor");
  if (id.empty()) id = uniqueId(processor->info().type);
  if (!isValidId(id))
    throw NetworkError("processor id '" + id + "' is not allowed: use letters, digits, '_' and '-'");
  if (find(id)) throw NetworkError("a processor with id '" + id + "' already exists");
  processor->id_ = id;
  processor->network_ = this;
  processor->invalidate(InvalidationLevel::InvalidResources);
  processors_.push_back(std::move(processor));
  byId_.emplace(id, processors_.back().get());
  return *processors_.back();
}

std::unique_ptr<Processor> Network::remove(std::string_view id) {
  auto it = std::find_if(processors_.begin(), processors_.end(), [&](auto& p) { return p->id() == id; });
  if (it == processors_.end()) return nullptr;
  Processor& p = **it;
  for (auto* in : p.inports_)
    for (auto* out : std::vector<Outport*>(in->connections_)) disconnect(*out, *in);
  for (auto* out : p.outports_)
    for (auto* in : std::vector<Inport*>(out->connections_)) disconnect(*out, *in);
  links_.erase(std::remove_if(links_.begin(), links_.end(),
                              [&](const PropertyLink& l) { return l.from.processor == id || l.to.processor == id; }),
               links_.end());
  linkIndexStale_ = true;
  auto owned = std::move(*it);
  processors_.erase(it);
  byId_.erase(byId_.find(owned->id()));
  owned->network_ = nullptr;
  return owned;
}

std::vector<std::string> Network::replace(std::string_view id, std::unique_ptr<Processor> replacement) {
  auto it = std::find_if(processors_.begin(), processors_.end(), [&](auto& p) { return p->id() == id; });
  if (it == processors_.end()) throw NetworkError("no processor '" + std::string(id) + "' to replace");
  Processor& old = **it;
  struct Edge {
    Outport* from;
    std::string fromName;
    Inport* to;
    std::string toName;
  };
  std::vector<Edge> edges;
  for (auto* in : old.inports_)
    for (auto* out : in->connections_) edges.push_back({out, {}, nullptr, in->name()});
  for (auto* out : old.outports_)
    for (auto* in : out->connections_) edges.push_back({nullptr, out->name(), in, {}});
  for (auto& e : edges) {
    if (e.from) disconnect(*e.from, *old.inport(e.toName));
    else disconnect(*old.outport(e.fromName), *e.to);
  }
  replacement->id_ = old.id_;
  replacement->network_ = this;
  replacement->invalidate(InvalidationLevel::InvalidResources);
  old.network_ = nullptr;
  std::unique_ptr<Processor> dropped = std::move(*it);
  *it = std::move(replacement);
  Processor& now = **it;
  byId_[now.id_] = &now;
  std::vector<std::string> lost;
  for (auto& e : edges) {
    Outport* from = e.from ? e.from : now.outport(e.fromName);
    Inport* to = e.to ? e.to : now.inport(e.toName);
    const std::string what = (e.from ? e.from->path() : now.id() + "." + e.fromName) + " -> " +
                             (e.to ? e.to->path() : now.id() + "." + e.toName);
    if (!from || !to) {
      lost.push_back(what + ": " + now.info().type + " has no such port");
      continue;
    }
    if (auto why = whyNotConnectable(*from, *to)) lost.push_back(*why);
    else connect(*from, *to);
  }
  for (const auto& l : std::vector<PropertyLink>(links_)) {
    if (l.from.processor != now.id() && l.to.processor != now.id()) continue;
    if (findProperty(l.from) && findProperty(l.to)) continue;
    lost.push_back("link " + l.from.toString() + " -> " + l.to.toString() + ": " + now.info().type +
                   " has no such property");
    removeLink(l);
  }
  return lost;
}

Processor* Network::find(std::string_view id) const {
  auto it = byId_.find(id);
  return it == byId_.end() ? nullptr : it->second;
}

bool Network::isDownstream(const Processor& from, const Processor& to) const {
  // O(V+E): each processor is expanded once.
  std::vector<const Processor*> stack{&from};
  std::unordered_set<const Processor*> seen{&from};
  while (!stack.empty()) {
    const Processor* p = stack.back();
    stack.pop_back();
    if (p == &to) return true;
    for (auto* out : p->outports())
      for (auto* in : out->connections())
        if (seen.insert(in->owner()).second) stack.push_back(in->owner());
  }
  return false;
}

namespace {

std::string connectionEnds(const Outport& from, const Inport& to) {
  return from.path() + " (" + std::string(from.dataType()) + ") to " + to.path() + " (" + std::string(to.dataType()) +
         ")";
}

std::string cycleMessage(const Outport& from, const Inport& to) {
  return "cannot connect " + connectionEnds(from, to) + ": it would close a cycle (" + from.owner()->id() +
         " already depends on " + to.owner()->id() + ")";
}

}  // namespace

std::optional<std::string> Network::whyNotConnectableIgnoringCycles(const Outport& from, const Inport& to) const {
  const std::string ends = connectionEnds(from, to);
  if (!from.owner() || from.owner()->network_ != this || !to.owner() || to.owner()->network_ != this)
    return "cannot connect " + ends + ": both processors must be in this network";
  if (from.dataType() != to.dataType()) return "cannot connect " + ends + ": the data types differ";
  if (from.owner() == to.owner()) return "cannot connect " + ends + ": a processor cannot feed itself";
  if (isConnected(from, to)) return "cannot connect " + ends + ": they are already connected";
  // A derived property must not end up writing upstream of its processor.
  for (const auto& l : links_) {
    const Property* source = findProperty(l.from);
    if (!source || !source->isDerived()) continue;
    const Processor* x = find(l.from.processor);
    const Processor* y = find(l.to.processor);
    auto reaches = [&](const Processor* a, const Processor* b) { return a == b || isDownstream(*a, *b); };
    if (x && y && reaches(y, from.owner()) && reaches(to.owner(), x))
      return "cannot connect " + ends + ": the derived " + l.from.toString() + " is linked to " + l.to.toString() +
             ", which would then be upstream of " + x->id();
  }
  return std::nullopt;
}

std::optional<std::string> Network::whyNotConnectable(const Outport& from, const Inport& to) const {
  if (auto why = whyNotConnectableIgnoringCycles(from, to)) return why;
  if (isDownstream(*to.owner(), *from.owner())) return cycleMessage(from, to);
  return std::nullopt;
}

void Network::attach(Outport& from, Inport& to) {
  if (!to.isMulti())
    for (auto* old : std::vector<Outport*>(to.connections_)) disconnect(*old, to);
  from.connections_.push_back(&to);
  to.connections_.push_back(&from);
  to.owner()->invalidate(InvalidationLevel::InvalidOutput);
}

void Network::connect(Outport& from, Inport& to) {
  if (auto why = whyNotConnectable(from, to)) throw NetworkError(*why);
  attach(from, to);
}

std::vector<std::optional<std::string>> Network::connectAll(std::span<const Connection> requests) {
  std::vector<std::optional<std::string>> result(requests.size());
  // 1. Every check but the cycle test, in order. A single inport that is
  //    taken refuses (no replacing: a workspace lists each input once).
  std::vector<std::size_t> made;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    if (!r.from || !r.to) {
      result[i] = "cannot connect a missing port";
      continue;
    }
    if (auto why = whyNotConnectableIgnoringCycles(*r.from, *r.to)) {
      result[i] = why;
      continue;
    }
    if (!r.to->isMulti() && r.to->isConnected()) {
      result[i] = "inport " + r.to->path() + " takes one connection and already has " +
                  r.to->connections().front()->path();
      continue;
    }
    attach(*r.from, *r.to);
    made.push_back(i);
  }
  if (made.empty()) return result;

  // 2. The graph by index; one topological sort (Kahn) says whether any of
  //    the new connections closed a cycle. The common case ends here.
  const std::size_t n = processors_.size();
  std::unordered_map<const Processor*, std::size_t> index;
  index.reserve(n);
  for (std::size_t i = 0; i < n; ++i) index.emplace(processors_[i].get(), i);
  std::vector<std::vector<std::size_t>> next(n);
  for (std::size_t i = 0; i < n; ++i)
    for (auto* out : processors_[i]->outports())
      for (auto* in : out->connections()) next[i].push_back(index.at(in->owner()));
  {
    std::vector<std::size_t> indegree(n, 0), ready;
    for (const auto& targets : next)
      for (auto t : targets) ++indegree[t];
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] == 0) ready.push_back(i);
    std::size_t sorted = 0;
    while (!ready.empty()) {
      const auto v = ready.back();
      ready.pop_back();
      ++sorted;
      for (auto t : next[v])
        if (--indegree[t] == 0) ready.push_back(t);
    }
    if (sorted == n) return result;
  }

  // 3. A cycle. Only a connection inside one strongly connected component
  //    (Tarjan, iterative) can lie on a cycle; the others stay. Those inside
  //    are undone and made again one at a time, in request order, each with
  //    a search for a path back that stays inside its component.
  std::vector<std::size_t> component(n, 0), componentSize;
  {
    constexpr std::size_t kUnseen = static_cast<std::size_t>(-1);
    std::vector<std::size_t> order(n, kUnseen), low(n, 0), stack;
    std::vector<bool> onStack(n, false);
    std::vector<std::pair<std::size_t, std::size_t>> calls;  // (node, next edge)
    std::size_t counter = 0;
    for (std::size_t root = 0; root < n; ++root) {
      if (order[root] != kUnseen) continue;
      auto enter = [&](std::size_t v) {
        order[v] = low[v] = counter++;
        stack.push_back(v);
        onStack[v] = true;
        calls.emplace_back(v, 0);
      };
      enter(root);
      while (!calls.empty()) {
        const std::size_t v = calls.back().first;
        if (calls.back().second < next[v].size()) {
          const std::size_t w = next[v][calls.back().second++];
          if (order[w] == kUnseen) enter(w);
          else if (onStack[w]) low[v] = std::min(low[v], order[w]);
          continue;
        }
        if (low[v] == order[v]) {
          const std::size_t id = componentSize.size();
          componentSize.push_back(0);
          for (std::size_t w = kUnseen; w != v;) {
            w = stack.back();
            stack.pop_back();
            onStack[w] = false;
            component[w] = id;
            ++componentSize[id];
          }
        }
        calls.pop_back();
        if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[v]);
      }
    }
  }
  // Per component, the requests inside it in request order.
  std::vector<std::vector<std::size_t>> inside(componentSize.size());
  for (auto i : made) {
    const auto& r = requests[i];
    const auto a = index.at(r.from->owner()), b = index.at(r.to->owner());
    if (component[a] == component[b] && isConnected(*r.from, *r.to)) {
      inside[component[a]].push_back(i);
      disconnect(*r.from, *r.to);
      auto& targets = next[a];
      targets.erase(std::find(targets.begin(), targets.end(), b));
    }
  }
  std::vector<std::vector<std::size_t>> members(componentSize.size());
  for (std::size_t v = 0; v < n; ++v)
    if (!inside[component[v]].empty()) members[component[v]].push_back(v);

  // Within a component, the sequential answer without a search per request:
  // the first request that closes a cycle is the end of the shortest prefix
  // that is cyclic together with what is accepted (found by doubling, then
  // bisecting, each test one topological sort of the component). It is
  // refused, the requests before it accepted, and the search goes on after
  // it: a topological sort per step, log steps per refused request. A
  // workspace built to be slow (a huge component with thousands of cycles)
  // meets a budget, and the rest of its component is refused unchecked.
  std::size_t budget = 100'000'000;
  std::vector<std::size_t> local(n, 0);
  for (std::size_t c = 0; c < inside.size(); ++c) {
    const auto& list = inside[c];
    if (list.empty()) continue;
    const auto& nodes = members[c];
    for (std::size_t k = 0; k < nodes.size(); ++k) local[nodes[k]] = k;
    std::vector<std::pair<std::size_t, std::size_t>> accepted;  // local edges: existing, then accepted
    for (auto v : nodes)
      for (auto w : next[v])
        if (component[w] == c) accepted.emplace_back(local[v], local[w]);
    auto edgeOf = [&](std::size_t i) {
      return std::make_pair(local[index.at(requests[i].from->owner())], local[index.at(requests[i].to->owner())]);
    };
    // Whether accepted + list[from, from + count) has no cycle (Kahn).
    std::vector<std::size_t> indegree, start, targets, ready;
    auto acyclic = [&](std::size_t from, std::size_t count) {
      const std::size_t m = accepted.size() + count, s = nodes.size();
      budget -= std::min(budget, s + m);
      indegree.assign(s, 0);
      start.assign(s + 1, 0);
      auto each = [&](auto&& f) {
        for (const auto& e : accepted) f(e);
        for (std::size_t k = 0; k < count; ++k) f(edgeOf(list[from + k]));
      };
      each([&](const auto& e) {
        ++start[e.first + 1];
        ++indegree[e.second];
      });
      for (std::size_t v = 0; v < s; ++v) start[v + 1] += start[v];
      targets.assign(m, 0);
      std::vector<std::size_t> fill(start.begin(), start.end() - 1);
      each([&](const auto& e) { targets[fill[e.first]++] = e.second; });
      ready.clear();
      for (std::size_t v = 0; v < s; ++v)
        if (indegree[v] == 0) ready.push_back(v);
      std::size_t sorted = 0;
      while (!ready.empty()) {
        const auto v = ready.back();
        ready.pop_back();
        ++sorted;
        for (std::size_t k = start[v]; k < start[v + 1]; ++k)
          if (--indegree[targets[k]] == 0) ready.push_back(targets[k]);
      }
      return sorted == s;
    };
    auto accept = [&](std::size_t from, std::size_t count) {
      for (std::size_t k = 0; k < count; ++k) {
        const auto& r = requests[list[from + k]];
        attach(*r.from, *r.to);
        accepted.push_back(edgeOf(list[from + k]));
      }
    };
    std::size_t pos = 0;
    while (pos < list.size()) {
      const std::size_t left = list.size() - pos;
      if (budget == 0) {
        for (std::size_t k = pos; k < list.size(); ++k) {
          const auto& r = requests[list[k]];
          result[list[k]] = "cannot connect " + connectionEnds(*r.from, *r.to) + ": it lies on a cycle among " +
                            std::to_string(nodes.size()) + " processors with too many cycles to check each connection";
        }
        break;
      }
      if (acyclic(pos, left)) {
        accept(pos, left);
        break;
      }
      // The shortest cyclic prefix has length in (good, bad].
      std::size_t good = 0, bad = 1;
      while (bad < left && acyclic(pos, bad)) {
        good = bad;
        bad = std::min(left, bad * 2);
      }
      while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        if (acyclic(pos, mid)) good = mid;
        else bad = mid;
      }
      accept(pos, bad - 1);
      const auto& r = requests[list[pos + bad - 1]];
      result[list[pos + bad - 1]] = cycleMessage(*r.from, *r.to);
      pos += bad;
    }
  }
  return result;
}

void Network::connect(std::string_view fromPath, std::string_view toPath) {
  Outport* from = findOutport(fromPath);
  if (!from) throw NetworkError("no outport '" + std::string(fromPath) + "'");
  Inport* to = findInport(toPath);
  if (!to) throw NetworkError("no inport '" + std::string(toPath) + "'");
  connect(*from, *to);
}

void Network::disconnect(Outport& from, Inport& to) {
  if (!isConnected(from, to)) return;
  erase(from.connections_, &to);
  erase(to.connections_, &from);
  to.owner()->invalidate(InvalidationLevel::InvalidOutput);
}

bool Network::isConnected(const Outport& from, const Inport& to) const {
  return std::find(from.connections_.begin(), from.connections_.end(), &to) != from.connections_.end();
}

std::vector<Connection> Network::connections() const {
  std::vector<Connection> out;
  for (auto& p : processors_)
    for (auto* o : p->outports())
      for (auto* in : o->connections()) out.push_back({o, in});
  return out;
}

Outport* Network::findOutport(std::string_view path) const {
  auto parts = splitPath(path);
  if (!parts) return nullptr;
  auto* p = find(parts->first);
  return p ? p->outport(parts->second) : nullptr;
}

Inport* Network::findInport(std::string_view path) const {
  auto parts = splitPath(path);
  if (!parts) return nullptr;
  auto* p = find(parts->first);
  return p ? p->inport(parts->second) : nullptr;
}

Property* Network::findProperty(std::string_view path) const {
  auto parts = splitPath(path);
  if (!parts) return nullptr;
  return findProperty(PropertyPath{parts->first, parts->second});
}

Property* Network::findProperty(const PropertyPath& path) const {
  auto* p = find(path.processor);
  return p ? p->property(path.property) : nullptr;
}

std::vector<Processor*> Network::predecessors(const Processor& p) const {
  std::vector<Processor*> out;
  for (auto* in : p.inports())
    for (auto* o : in->connections())
      if (std::find(out.begin(), out.end(), o->owner()) == out.end()) out.push_back(o->owner());
  return out;
}

void Network::addLink(const PropertyLink& link) {
  Property* from = findProperty(link.from);
  Property* to = findProperty(link.to);
  if (!from) throw NetworkError("cannot link: no property '" + link.from.toString() + "'");
  if (!to) throw NetworkError("cannot link: no property '" + link.to.toString() + "'");
  if (from == to) throw NetworkError("cannot link " + link.from.toString() + " to itself");
  if (!from->canLinkTo(*to) && !to->canLinkTo(*from))  // either side may accept (a placeholder's takes anything)
    throw NetworkError("cannot link " + link.from.toString() + " (" + std::string(from->typeName()) + ") to " +
                       link.to.toString() + " (" + std::string(to->typeName()) + "): the types differ");
  for (const auto& l : links_)
    if ((l.from == link.from && l.to == link.to) || (l.from == link.to && l.to == link.from))
      throw NetworkError("properties " + link.from.toString() + " and " + link.to.toString() +
                         " are already linked");
  if (to->isDerived() || (link.bidirectional && from->isDerived()))
    throw NetworkError("cannot link to " + (to->isDerived() ? link.to : link.from).toString() +
                       ": it is derived (computed by its processor), so it can only be the source of a one-way link");
  if (from->isDerived()) {
    const Processor* source = find(link.from.processor);
    const Processor* target = find(link.to.processor);
    if (target != source && isDownstream(*target, *source))
      throw NetworkError("cannot link " + link.from.toString() + " to " + link.to.toString() + ": " +
                         link.to.processor + " is upstream of " + link.from.processor +
                         ", and a processor never writes a property of a processor it depends on");
  }
  links_.push_back(link);
  if (!linkIndexStale_) {  // kept up to date rather than rebuilt: loading N links stays linear
    linkIndex_.emplace(link.from.toString(), links_.size() - 1);
    linkIndex_.emplace(link.to.toString(), links_.size() - 1);
  }
  to->copyValueFrom(*from);
}

void Network::removeLink(const PropertyLink& link) {
  links_.erase(std::remove(links_.begin(), links_.end(), link), links_.end());
  linkIndexStale_ = true;
}

const std::unordered_multimap<std::string, std::size_t>& Network::linkIndex() {
  if (linkIndexStale_) {
    linkIndex_.clear();
    for (std::size_t i = 0; i < links_.size(); ++i) {
      linkIndex_.emplace(links_[i].from.toString(), i);
      linkIndex_.emplace(links_[i].to.toString(), i);
    }
    linkIndexStale_ = false;
  }
  return linkIndex_;
}

// A change spreads as one wave, breadth first: the first call (the change
// from outside) drains a queue, and the changes its copies cause only join
// the queue. Every property the wave reaches is copied into at most once,
// which ends link cycles, and nothing is copied per level, so a chain of N
// links costs O(N) time, memory and stack instead of a copy of every link
// at every level of a recursion N deep.
void Network::propagateLinks(Property& changed) {
  if (links_.empty()) return;
  if (!wave_.reached.insert(&changed).second) return;
  wave_.pending.push_back(&changed);
  if (wave_.draining) return;
  wave_.draining = true;
  struct EndOfWave {
    LinkWave& wave;
    ~EndOfWave() { wave = LinkWave{}; }
  } endOfWave{wave_};
  std::vector<PropertyPath> targets;
  std::vector<std::size_t> order;
  while (!wave_.pending.empty()) {
    Property& source = *wave_.pending.front();
    wave_.pending.pop_front();
    // Links name a property by the processor of this network that holds it:
    // for a composite's exposed property (an inner processor's object) that
    // is the composite. The match is then by identity, as the links are
    // followed in the order they were made. The targets are copied out
    // first because a copy may change the links.
    targets.clear();
    order.clear();
    const Processor* holder = source.owner();
    while (holder && holder->network_ != this) holder = holder->network_ ? holder->network_->owner() : nullptr;
    if (!holder) continue;
    const auto& index = linkIndex();
    for (auto [it, last] = index.equal_range(holder->id() + "." + source.id()); it != last; ++it)
      order.push_back(it->second);
    std::sort(order.begin(), order.end());
    for (std::size_t i : order) {
      const PropertyLink& l = links_[i];
      if (findProperty(l.from) == &source) targets.push_back(l.to);
      else if (l.bidirectional && findProperty(l.to) == &source) targets.push_back(l.from);
    }
    for (const auto& target : targets) {
      Property* dst = findProperty(target);
      if (dst && !wave_.reached.contains(dst)) dst->copyValueFrom(source);
    }
  }
}

std::vector<Property*> Network::timeProperties() const {
  std::vector<Property*> out;
  if (!timeTargets_.empty()) {
    for (const auto& t : timeTargets_)
      if (Property* p = findProperty(t)) out.push_back(p);
    return out;
  }
  // The strongest offer present wins: selectors' steps over a source's.
  auto best = Property::TimeOffer::None;
  for (const auto& p : processors_)
    for (Property* prop : p->properties()) {
      if (prop->timeOffer() == Property::TimeOffer::None) continue;
      if (prop->timeOffer() > best) {
        best = prop->timeOffer();
        out.clear();
      }
      if (prop->timeOffer() == best) out.push_back(prop);
    }
  return out;
}

void Network::setTime(int step) {
  const auto targets = timeProperties();
  if (targets.empty())
    throw NetworkError(timeTargets_.empty()
                           ? "nothing drives time: no TimeStepSelector or MotionEdges, and the workspace names no \"time\""
                           : "the workspace's \"time\" names no property of this network");
  for (Property* p : targets)
    if (auto err = p->fromJson(step)) throw NetworkError("cannot set the time on " + p->owner()->id() + "." + p->id() + ": " + *err);
}

}  // namespace voxflow
