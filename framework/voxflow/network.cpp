#include "voxflow/network.h"

#include <algorithm>
#include <cctype>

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
  auto owned = std::move(*it);
  processors_.erase(it);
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
  for (auto& p : processors_)
    if (p->id() == id) return p.get();
  return nullptr;
}

bool Network::isDownstream(const Processor& from, const Processor& to) const {
  std::vector<const Processor*> stack{&from};
  std::vector<const Processor*> seen;
  while (!stack.empty()) {
    const Processor* p = stack.back();
    stack.pop_back();
    if (p == &to) return true;
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
    seen.push_back(p);
    for (auto* out : p->outports())
      for (auto* in : out->connections()) stack.push_back(in->owner());
  }
  return false;
}

std::optional<std::string> Network::whyNotConnectable(const Outport& from, const Inport& to) const {
  const std::string ends = from.path() + " (" + std::string(from.dataType()) + ") to " + to.path() + " (" +
                           std::string(to.dataType()) + ")";
  if (!from.owner() || from.owner()->network_ != this || !to.owner() || to.owner()->network_ != this)
    return "cannot connect " + ends + ": both processors must be in this network";
  if (from.dataType() != to.dataType()) return "cannot connect " + ends + ": the data types differ";
  if (from.owner() == to.owner()) return "cannot connect " + ends + ": a processor cannot feed itself";
  if (isDownstream(*to.owner(), *from.owner()))
    return "cannot connect " + ends + ": it would close a cycle (" + from.owner()->id() +
           " already depends on " + to.owner()->id() + ")";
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

void Network::connect(Outport& from, Inport& to) {
  if (auto why = whyNotConnectable(from, to)) throw NetworkError(*why);
  if (!to.isMulti())
    for (auto* old : std::vector<Outport*>(to.connections_)) disconnect(*old, to);
  from.connections_.push_back(&to);
  to.connections_.push_back(&from);
  to.owner()->invalidate(InvalidationLevel::InvalidOutput);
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
  to->copyValueFrom(*from);
}

void Network::removeLink(const PropertyLink& link) {
  links_.erase(std::remove(links_.begin(), links_.end(), link), links_.end());
}

void Network::propagateLinks(Property& changed) {
  if (links_.empty()) return;
  if (std::find(propagating_.begin(), propagating_.end(), &changed) != propagating_.end()) return;
  propagating_.push_back(&changed);
  // By identity, not by owner id: a composite's exposed property is an
  // inner processor's, reached here under the composite's id.
  const auto links = links_;  // a link target's change may not add links, but be safe anyway
  for (const auto& l : links) {
    const PropertyPath* target = nullptr;
    if (l.from.property == changed.id() || l.to.property == changed.id()) {
      if (findProperty(l.from) == &changed) target = &l.to;
      else if (l.bidirectional && findProperty(l.to) == &changed) target = &l.from;
    }
    if (!target) continue;
    Property* dst = findProperty(*target);
    if (dst && std::find(propagating_.begin(), propagating_.end(), dst) == propagating_.end())
      dst->copyValueFrom(changed);
  }
  propagating_.pop_back();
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
