#include "generator/differentiate.h"

#include <algorithm>
#include <set>
#include <utility>

namespace underact::gen {

using SymbolSet = std::set<ex, GiNaC::ex_is_less>;

Tangents::Tangents(std::vector<ex> wrt) : wrt_(std::move(wrt)) {
  for (std::size_t j = 0; j < wrt_.size(); ++j) {
    std::vector<ex> unit(wrt_.size(), ex(0));
    unit[j] = 1;
    d_[wrt_[j]] = std::move(unit);
  }
}

const std::vector<ex>* Tangents::find(const ex& s) const {
  const auto it = d_.find(s);
  return it == d_.end() ? nullptr : &it->second;
}

ex Tangents::of(const ex& e, std::size_t j) const {
  SymbolSet reads;
  collect_symbols(e, reads);
  ex sum = 0;
  for (const ex& u : reads)
    if (const std::vector<ex>* du = find(u); du && !(*du)[j].is_zero())
      sum += e.diff(GiNaC::ex_to<symbol>(u)) * (*du)[j];
  return sum;
}

Tangents differentiate(Builder& B, std::size_t first, const std::vector<ex>& wrt) {
  Tangents t(wrt);
  const std::size_t m = wrt.size();
  // A copy: B grows as the tangents are appended.
  const std::vector<Statement> body(B.statements().begin() + static_cast<std::ptrdiff_t>(first),
                                    B.statements().end());
  // Each symbol with tangents by where it is defined (wrt's index, then the statement's): the
  // order the partials are bound in, so that the emitted text does not depend on GiNaC's
  // ordering of symbols (their hashes follow the addresses of its type objects).
  std::map<ex, std::size_t, GiNaC::ex_is_less> rank;
  for (std::size_t j = 0; j < m; ++j) rank[wrt[j]] = j;
  for (const Statement& s : body) {
    if (s.kind != Statement::Kind::assign) continue;
    // The chain rule over the symbols the value reads that depend on wrt: each partial
    // derivative once (shared by every direction), then dt/dx_j = sum_u (df/du) du/dx_j.
    SymbolSet reads;
    collect_symbols(s.value, reads);
    std::vector<std::pair<std::size_t, ex>> ranked;
    for (const ex& u : reads)
      if (const auto r = rank.find(u); r != rank.end()) ranked.emplace_back(r->second, u);
    std::sort(ranked.begin(), ranked.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::pair<ex, const std::vector<ex>*>> partials;
    const std::string name = s.target.get_name();
    for (const auto& [r, u] : ranked) {
      const ex partial = s.value.diff(GiNaC::ex_to<symbol>(u));
      if (!partial.is_zero()) partials.emplace_back(B.let("p" + name, partial), t.find(u));
    }
    if (partials.empty()) continue;
    std::vector<ex> dt(m, ex(0));
    bool any = false;
    for (std::size_t j = 0; j < m; ++j) {
      ex sum = 0;
      for (const auto& [partial, du] : partials)
        if (!(*du)[j].is_zero()) sum += partial * (*du)[j];
      if (sum.is_zero()) continue;
      dt[j] = B.let("d" + name, sum);
      any = true;
    }
    if (any) {
      t.d_[s.target] = std::move(dt);
      const std::size_t next = rank.size();
      rank[s.target] = next;
    }
  }
  return t;
}

ExMatrix jacobian_of(Builder& B, const Tangents& t, const std::vector<ex>& outputs,
                     const std::string& hint) {
  const int rows = static_cast<int>(outputs.size()), cols = static_cast<int>(t.wrt().size());
  ExMatrix J(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      J(i, j) =
          B.let(hint, t.of(outputs[static_cast<std::size_t>(i)], static_cast<std::size_t>(j)));
  return J;
}

}  // namespace underact::gen
