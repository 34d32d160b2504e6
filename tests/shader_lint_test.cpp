// Two rules for every shader, checked on its embedded SPIR-V.
//
// 1. No branch on uniform values alone. lavapipe (Mesa 22.3) "inlines" such values:
// when an `if`, a `switch` or a stored value depends only on uniform-buffer or push-constant
// data, it recompiles the shader with those values as constants at every pipeline bind, with no
// cache of its own (the disk cache only shortens the compile). Two such branches on the viewer's
// LOD-colour flag cost 4 ms a frame at 10,000 characters and 250 ms with a cold shader cache
// (docs/perf/journal.md). Options belong in selects (`mix`), specialization constants or buffer data.
//
// The check reads the embedded SPIR-V: a branch condition is flagged when it is computed only
// from constants and loads of Uniform or PushConstant memory, directly or through local
// variables whose every store is such a value. (lavapipe also inlines loop bounds compared with
// an induction variable; those are allowed here: a uniform bound that does not halve the shader
// is inlined once, not at every bind.)
//
// 2. No read of a writeonly buffer. glslang lets one through when the buffer's element is passed
// to a function by value (the map pass once read back the impostor quad it had just written):
// the SPIR-V then loads a NonReadable block, undefined on real GPUs and silently fine on lavapipe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "vantage_lint_shaders.h"
#include "vantage_shaders.h"

namespace {

enum Op : std::uint32_t {
  kOpExtInst = 12, kOpTypePointer = 32, kOpConstantTrue = 41, kOpSpecConstantOp = 52,
  kOpVariable = 59, kOpLoad = 61, kOpStore = 62, kOpAccessChain = 65, kOpInBoundsAccessChain = 66,
  kOpDecorate = 71, kOpMemberDecorate = 72, kOpVectorShuffle = 79, kOpCompositeConstruct = 80,
  kOpCompositeExtract = 81, kOpCompositeInsert = 82, kOpCopyObject = 83,
  kOpBranchConditional = 250, kOpSwitch = 251,
};
enum StorageClass : std::uint32_t { kUniform = 2, kPushConstant = 9 };
constexpr std::uint32_t kNonReadable = 25;  // decoration

// Calls f(opcode, operands) for every instruction of a SPIR-V module.
template <class F>
void forEachInstruction(std::span<const std::uint32_t> words, F&& f) {
  for (std::size_t i = 5; i < words.size();) {
    const std::uint32_t count = words[i] >> 16, op = words[i] & 0xFFFFu;
    if (count == 0 || i + count > words.size()) break;
    f(op, words.subspan(i + 1, count - 1));
    i += count;
  }
}

// The loads whose pointer leads into a NonReadable (writeonly) variable or block.
int writeonlyReads(std::span<const std::uint32_t> words) {
  std::unordered_set<std::uint32_t> nonReadable;          // decorated ids (variables, block types)
  std::unordered_map<std::uint32_t, std::uint32_t> pointee, variableType, base;
  std::vector<std::uint32_t> loads;                        // their pointers
  forEachInstruction(words, [&](std::uint32_t op, std::span<const std::uint32_t> w) {
    if (op == kOpDecorate && w.size() >= 2 && w[1] == kNonReadable) nonReadable.insert(w[0]);
    if (op == kOpMemberDecorate && w.size() >= 3 && w[2] == kNonReadable) nonReadable.insert(w[0]);
    if (op == kOpTypePointer) pointee[w[0]] = w[2];
    if (op == kOpVariable) variableType[w[1]] = w[0];
    if (op == kOpAccessChain || op == kOpInBoundsAccessChain) base[w[1]] = w[2];
    if (op == kOpLoad) loads.push_back(w[2]);
  });
  int n = 0;
  for (std::uint32_t pointer : loads) {
    while (base.contains(pointer)) pointer = base[pointer];
    const auto type = variableType.find(pointer);
    if (type == variableType.end()) continue;
    n += nonReadable.contains(pointer) || nonReadable.contains(pointee[type->second]);
  }
  return n;
}

// Conversions, arithmetic, relational, logical and bit operations: a result type, a result id,
// then only id operands. Everything else that has a result (image reads, atomics, buffer sizes,
// phis, calls, parameters) counts as varying.
bool isValueOp(std::uint32_t op) {
  return (op >= 109 && op <= 124) || (op >= 126 && op <= 152) || (op >= 154 && op <= 205);
}

struct Def {
  std::uint32_t op = 0;
  std::vector<std::uint32_t> ids;  // the operands that are ids
  std::uint32_t storage = 0;       // OpVariable
};

class UniformBranchLint {
 public:
  explicit UniformBranchLint(std::span<const std::uint32_t> words) {
    forEachInstruction(words, [this](std::uint32_t op, std::span<const std::uint32_t> w) { read(op, w); });
  }

  // The branches and switches whose condition or selector depends on uniform values alone.
  int uniformBranches() {
    int n = 0;
    for (std::uint32_t id : conditions_) {
      const Value v = value(id);
      if (v.uniformOnly && v.readsUniform) ++n;
    }
    return n;
  }

 private:
  struct Value {
    bool uniformOnly = false;   // constants and uniform loads only
    bool readsUniform = false;  // at least one uniform load
  };

  void read(std::uint32_t op, std::span<const std::uint32_t> w) {
    auto def = [&](std::size_t firstId, std::size_t endId) {
      Def d{op, {}, 0};
      for (std::size_t k = firstId; k < std::min(endId, w.size()); ++k) d.ids.push_back(w[k]);
      defs_[w[1]] = d;
    };
    if (op >= kOpConstantTrue && op <= kOpSpecConstantOp) {
      constants_.insert(w[1]);
    } else if (op == 1 /* OpUndef */) {
      constants_.insert(w[1]);
    } else if (op == kOpVariable) {
      defs_[w[1]] = Def{op, {}, w[2]};
    } else if (op == kOpLoad) {
      def(2, 3);
    } else if (op == kOpStore) {
      stores_[w[0]].push_back(w[1]);
    } else if (op == kOpAccessChain || op == kOpInBoundsAccessChain || op == kOpCompositeConstruct ||
               op == kOpCopyObject || isValueOp(op)) {
      def(2, w.size());
    } else if (op == kOpExtInst) {
      def(4, w.size());
    } else if (op == kOpVectorShuffle) {
      def(2, 4);
    } else if (op == kOpCompositeExtract) {
      def(2, 3);
    } else if (op == kOpCompositeInsert) {
      def(2, 4);
    } else if (op == kOpBranchConditional || op == kOpSwitch) {
      conditions_.push_back(w[0]);
    }
  }

  // The variable an access chain starts from.
  std::uint32_t root(std::uint32_t pointer) const {
    for (auto it = defs_.find(pointer); it != defs_.end() && it->second.op != kOpVariable;
         it = defs_.find(pointer)) {
      if (it->second.op != kOpAccessChain && it->second.op != kOpInBoundsAccessChain) return 0;
      pointer = it->second.ids[0];
    }
    return pointer;
  }

  // Stores into a variable (through any access chain into it).
  std::vector<std::uint32_t> storesInto(std::uint32_t variable) const {
    std::vector<std::uint32_t> objects;
    for (const auto& [pointer, values] : stores_)
      if (root(pointer) == variable) objects.insert(objects.end(), values.begin(), values.end());
    return objects;
  }

  Value value(std::uint32_t id) {
    if (constants_.contains(id)) return {true, false};
    if (auto m = memo_.find(id); m != memo_.end()) return m->second;
    memo_[id] = {};  // a cycle (a variable fed by itself) counts as varying
    Value v{};
    const auto it = defs_.find(id);
    if (it != defs_.end()) v = evaluate(it->second);
    memo_[id] = v;
    return v;
  }

  Value all(const std::vector<std::uint32_t>& ids) {
    Value v{true, false};
    for (std::uint32_t id : ids) {
      const Value o = value(id);
      v.uniformOnly = v.uniformOnly && o.uniformOnly;
      v.readsUniform = v.readsUniform || o.readsUniform;
    }
    return v;
  }

  Value evaluate(const Def& d) {
    // Pointers: a variable is fixed, an access chain as uniform as its indices (what they point
    // into is judged by the load).
    if (d.op == kOpVariable) return {true, false};
    if (d.op == kOpAccessChain || d.op == kOpInBoundsAccessChain) {
      return all({d.ids.begin() + 1, d.ids.end()});
    }
    if (d.op != kOpLoad) {
      const Value v = all(d.ids);
      return d.ids.empty() ? Value{} : v;
    }
    const std::uint32_t pointer = d.ids[0], variable = root(pointer);
    const auto var = defs_.find(variable);
    if (variable == 0 || var == defs_.end()) return {};
    Value v = value(pointer);  // the access chain's indices
    if (var->second.storage == kUniform || var->second.storage == kPushConstant) {
      v.readsUniform = true;
      return v;
    }
    // A local or private variable: what was stored into it.
    const std::vector<std::uint32_t> stored = storesInto(variable);
    if (stored.empty()) return {};
    const Value s = all(stored);
    return {v.uniformOnly && s.uniformOnly, v.readsUniform || s.readsUniform};
  }

  std::unordered_map<std::uint32_t, Def> defs_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> stores_;  // pointer -> objects
  std::unordered_map<std::uint32_t, Value> memo_;
  std::unordered_set<std::uint32_t> constants_;
  std::vector<std::uint32_t> conditions_;
};

TEST(ShaderLint, FindsEveryBranchOnUniformValuesAlone) {
  EXPECT_EQ(UniformBranchLint(vantage::lint_shaders::lint_uniform_branch_vert).uniformBranches(), 3);
}

TEST(ShaderLint, AllowsSelectsBufferDataAndSpecializationConstants) {
  EXPECT_EQ(UniformBranchLint(vantage::lint_shaders::lint_clean_branch_vert).uniformBranches(), 0);
}

TEST(ShaderLint, NoEngineShaderBranchesOnUniformValuesAlone) {
  ASSERT_FALSE(vantage::shaders::all.empty());
  for (const auto& shader : vantage::shaders::all)
    EXPECT_EQ(UniformBranchLint(shader.words).uniformBranches(), 0)
        << shader.file << ": a branch on uniform values alone (lavapipe recompiles it at every bind)";
}

TEST(ShaderLint, FindsAReadOfAWriteonlyBuffer) {
  EXPECT_EQ(writeonlyReads(vantage::lint_shaders::lint_writeonly_read_comp), 1);
  EXPECT_EQ(writeonlyReads(vantage::lint_shaders::lint_clean_branch_vert), 0);  // a readonly buffer
}

TEST(ShaderLint, NoEngineShaderReadsAWriteonlyBuffer) {
  for (const auto& shader : vantage::shaders::all)
    EXPECT_EQ(writeonlyReads(shader.words), 0) << shader.file << ": reads a writeonly buffer";
}

}  // namespace
