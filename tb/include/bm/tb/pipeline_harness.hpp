#pragma once
// The Verilator harness of the whole pipeline (rtl/bm_top.sv, any number of
// pipes), no --timing: it owns the clock and, cycle by cycle,
//   - offers each pipe its triangles and fragments from the shared host
//     stream at the shared source pattern's cycles (pipe_stimulus.hpp),
//   - serves the pipes' texture ports with the TLM's memory-system model,
//     all pipes' requests of a cycle presented together (texture_port.hpp),
//   - drives each sink's ready from the shared seeded pattern (TIMING.md
//     section 7),
//   - writes each draw's state through the pipe's configuration port
//     between draws (TIMING.md section 10: the first write on the cycle after
//     the pipe's last fragment of the draw before, the next ones as they are
//     taken, and the draw's fragments from the cycle after its COMMIT), and
//   - hands every fragment out of a sink, with its cycle, to the scoreboard,
//     and every stage's accepts (bm_top accept_o) too.
// Cycle 0 is the first cycle after reset and the first draw's state, which
// the harness writes through the port before it (the TLM model's cycle 0:
// that state is loaded before the frame).
//
// Phases: the constructor builds and resets the model and sets the frame
// constants (setup); run() streams the frame; finish() checks that the pipe
// drained, stays quiet, that no assertion fired and no configuration error
// was flagged.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/model/pipe_state.hpp"
#include "bm/tb/clocked_model.hpp"
#include "bm/tb/pipe_stimulus.hpp"
#include "bm/tb/ports.hpp"
#include "bm/tb/scoreboard.hpp"
#include "bm/tb/texture_port.hpp"
#include "bm/tlm/patterns.hpp"

namespace bm::tb {

struct HarnessOptions {
  std::uint32_t x_seed = 1;  // random values of registers without reset
  TraceWindow trace;         // cycles of the scored pass; no path, no waveform
  // Reset the pipeline on this cycle of a first pass over the frame, then
  // stream the whole frame again (which is what the scoreboard sees); -1: no.
  Cycle reset_at = -1;
  Cycle stall_limit = 200000;  // cycles without any sink output: a hang
  Cycle quiet_cycles = 64;     // after the last fragment, outputs must stay low
  // finish() writes the coverage points here (a coverage build only).
  std::string coverage_path;
};

struct HarnessResult {
  Cycle cycles = 0;  // 1 + the last sink cycle
  std::int64_t fragments = 0;
  std::int64_t memory_requests = 0;
  std::vector<std::string> errors;  // protocol, hang, assertion
};

// Field widths of bm_top's ports, from the parameter set it was built for.
struct PortLayout {
  int frame_bits, vector_bits, weight_bits, coef_bits, output_bits, word_bits;
  static constexpr int kCoordBits = 16;
  static constexpr int kAddrBits = 32;
  static constexpr int kCfgAddrBits = model::kConfigAddrBits;
  static constexpr int kCfgDataBits = 64;
  static constexpr int kLevelBits = 5;
  static constexpr int kMaxLevels = 16;
  // The filtering fields: u and v (u0.U, one more bit for a clamped 1) and
  // lambda (u4.Lambda).
  int uv_bits, lod_bits;
  explicit PortLayout(const model::Params& p)
      : frame_bits(p.host.frame_bits),
        vector_bits(p.host.vector_bits),
        weight_bits(p.host.bary_frac_bits + 1),
        coef_bits(p.host.coef_frac_bits + 1),
        output_bits(p.angular_unit.output_bits),
        word_bits(8 * model::texel_bytes(p)),
        uv_bits(p.host.uv_frac_bits + 1),
        lod_bits(p.host.lod_frac_bits + 4) {}
};

template <class Model>
class PipelineHarness {
 public:
  // Every fragment out of the sinks goes to the scoreboard and, if given, to
  // `observed` (in sink order), so runs with different X seeds can be compared.
  PipelineHarness(const model::HostStream& host, const model::Params& p, Scoreboard& scoreboard,
                  const HarnessOptions& o, std::vector<FragmentResult>* observed = nullptr)
      : host_(host),
        params_(p),
        layout_(p),
        options_(o),
        scoreboard_(scoreboard),
        observed_(observed),
        pipes_(p.microarchitecture.pipes),
        initial_writes_(model::state_writes(model::initial_state(host), p)),
        model_(o.x_seed,
               shifted(o.trace, o.reset_at, static_cast<std::uint64_t>(initial_writes_.size()))) {
    if (static_cast<int>(scoreboard.pipes().size()) != pipes_) {
      throw std::invalid_argument("the scoreboard expects another number of pipes");
    }
    if (host.width > (1 << PortLayout::kCoordBits) || host.texture->width >= (1 << 16)) {
      throw std::invalid_argument("the RTL takes pixel and texel coordinates below 65536");
    }
    Model& io = model_.io();
    put_bits(io.tex_width_i, 0, PortLayout::kCoordBits, host.texture->width);
    if (host.mips != nullptr) load_mip_chain();
    idle_inputs();
    model_.reset();
    load_initial_state();
  }

  HarnessResult run() {
    if (options_.reset_at >= 0) {
      // A first pass, cut off by a reset wherever it stands.
      stream(nullptr, options_.reset_at);
      idle_inputs();
      model_.reset();
      load_initial_state();
    }
    result_ = {};
    stream(&scoreboard_, -1);
    return result_;
  }

  // The pipe must be empty and quiet: nothing more comes out, no request is
  // issued, no response is owed, and no assertion fired.
  HarnessResult finish() {
    Model& io = model_.io();
    for (Cycle c = 0; c < options_.quiet_cycles; ++c) {
      for (int i = 0; i < pipes_; ++i) put_bits(io.out_ready_i, i, 1, 1);
      model_.settle();
      for (int i = 0; i < pipes_; ++i) {
        if (unsigned_bits(io.out_valid_o, i, 1) != 0) {
          error("pipe " + std::to_string(i) + " delivered a fragment after the frame");
        }
        if (unsigned_bits(io.req_valid_o, i, 1) != 0) {
          error("pipe " + std::to_string(i) + " requested a texel after the frame");
        }
      }
      model_.tick();
    }
    if (memory_ && !memory_->idle()) error("a texture response was still owed at the end");
    for (int i = 0; i < pipes_; ++i) {
      const std::int64_t flags = unsigned_bits(io.cfg_error_o, 4 * i, 4);
      if (flags != 0) {
        error("pipe " + std::to_string(i) + " flagged configuration errors " +
              std::to_string(flags) + " (cfg_error_o; rtl/REGISTERS.md)");
      }
    }
    if (model_.failed()) error("an RTL assertion failed (see the log)");
    if (!options_.coverage_path.empty()) model_.write_coverage(options_.coverage_path);
    return result_;
  }

 private:
  struct PipeState {
    std::size_t next_triangle = 0;
    std::size_t next_fragment = 0;
    bool triangle_loaded = false;  // the head triangle's words are on the port
    bool fragment_loaded = false;
    // TIMING.md section 10: the state changes executed, the next write of
    // the one under way, the cycle a write may come (after the last
    // fragment's L2 accept or the last COMMIT), and the cycle the current
    // draw's fragments may come (after its COMMIT).
    std::size_t changes = 0;
    std::size_t write = 0;
    Cycle free = 0;
    Cycle not_before = 0;
  };

  // What each pipe is fed: the scoreboard's pipes, so both agree.
  const std::vector<PipeStimulus>& stimulus() const { return scoreboard_.pipes(); }

  // ClockedModel counts cycles from its construction: a reset takes 2 edges,
  // and with reset_at the first pass and a second reset come before the
  // scored pass, whose cycles the window names.
  // Each pass starts with a reset and the first draw's state (`load` cycles).
  static TraceWindow shifted(TraceWindow w, Cycle reset_at, std::uint64_t load) {
    const std::uint64_t pass = 2 + load;
    const std::uint64_t before =
        pass + (reset_at >= 0 ? static_cast<std::uint64_t>(reset_at) + pass : 0);
    w.first += before;
    w.last += before;
    return w;
  }

  void error(const std::string& e) {
    if (result_.errors.size() < 16) result_.errors.push_back(e);
  }

  // The mip chain's frame constants: level 0's size, the level count, the
  // edge mode and each level's byte address (TIMING.md section 4: the
  // levels one after the other, level 0 first).
  void load_mip_chain() {
    Model& io = model_.io();
    const model::VectorMipChain& mips = *host_.mips;
    if (mips.levels.size() > static_cast<std::size_t>(PortLayout::kMaxLevels) ||
        mips.levels.front().width >= (1 << 16) || mips.levels.front().height >= (1 << 16)) {
      throw std::invalid_argument("the RTL takes mip chains of at most 16 levels below 65536");
    }
    constexpr int kA = PortLayout::kAddrBits;
    const std::vector<std::uint64_t> bases = mip_level_addresses(host_, params_);
    for (std::size_t l = 0; l < bases.size(); ++l) {
      if (bases[l] >= (std::uint64_t{1} << kA)) {
        throw std::invalid_argument("the mip chain does not fit the RTL's 32-bit addresses");
      }
      put_bits(io.tex_base_i, static_cast<int>(l) * kA, kA, static_cast<std::int64_t>(bases[l]));
    }
    put_bits(io.tex_width_i, 0, PortLayout::kCoordBits, mips.levels.front().width);
    put_bits(io.tex_height_i, 0, PortLayout::kCoordBits, mips.levels.front().height);
    put_bits(io.tex_levels_i, 0, PortLayout::kLevelBits, static_cast<int>(mips.levels.size()));
    put_bits(io.tex_wrap_i, 0, 1, host_.edge == golden::Edge::kWrap ? 1 : 0);
  }

  void idle_inputs() {
    Model& io = model_.io();
    for (int i = 0; i < pipes_; ++i) {
      put_bits(io.cfg_valid_i, i, 1, 0);
      put_bits(io.tri_valid_i, i, 1, 0);
      put_bits(io.frag_valid_i, i, 1, 0);
      put_bits(io.resp_valid_i, i, 1, 0);
      put_bits(io.req_ready_i, i, 1, 1);
      put_bits(io.out_ready_i, i, 1, 0);
    }
  }

  void put_write(int pipe, const model::StateWrite& w) {
    Model& io = model_.io();
    put_bits(io.cfg_valid_i, pipe, 1, 1);
    put_bits(io.cfg_addr_i, pipe * PortLayout::kCfgAddrBits, PortLayout::kCfgAddrBits, w.addr);
    put_bits(io.cfg_data_i, pipe * PortLayout::kCfgDataBits, PortLayout::kCfgDataBits,
             static_cast<std::int64_t>(w.data));
  }

  // The first draw's state, into every pipe, one write per cycle after the
  // reset (an empty pipe is always ready).
  void load_initial_state() {
    Model& io = model_.io();
    for (const model::StateWrite& w : initial_writes_) {
      for (int i = 0; i < pipes_; ++i) put_write(i, w);
      model_.settle();
      for (int i = 0; i < pipes_; ++i) {
        if (unsigned_bits(io.cfg_ready_o, i, 1) == 0) {
          error("pipe " + std::to_string(i) + " was not ready for the first draw's state");
        }
      }
      model_.tick();
    }
    for (int i = 0; i < pipes_; ++i) put_bits(io.cfg_valid_i, i, 1, 0);
  }

  static std::int64_t component(const model::FxVec3& v, int c) {
    return c == 0 ? v.x : (c == 1 ? v.y : v.z);
  }

  // Component c of vertex k is field 3k + c of each bus (rtl/bm_l1_rotate.sv).
  void load_triangle(int pipe, int triangle) {
    Model& io = model_.io();
    const std::array<model::VertexWord, 3> v = model::triangle_words(host_, triangle);
    const int f = layout_.frame_bits;
    const int b = layout_.vector_bits;
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        const int field = 9 * pipe + 3 * k + c;
        put_bits(io.tangent_i, field * f, f, component(v[k].frame.t, c));
        put_bits(io.bitangent_i, field * f, f, component(v[k].frame.b, c));
        put_bits(io.normal_i, field * f, f, component(v[k].frame.n, c));
        put_bits(io.light_i, field * b, b, component(v[k].l, c));
        put_bits(io.half_i, field * b, b, component(v[k].h, c));
      }
    }
  }

  void load_fragment(int pipe, std::size_t position) {
    Model& io = model_.io();
    const PipeStimulus& s = stimulus()[static_cast<std::size_t>(pipe)];
    const model::HostFragment& f = host_.fragments[static_cast<std::size_t>(s.fragments[position])];
    constexpr int kC = PortLayout::kCoordBits;
    put_bits(io.w1_i, pipe * layout_.weight_bits, layout_.weight_bits, f.word.w1);
    put_bits(io.w2_i, pipe * layout_.weight_bits, layout_.weight_bits, f.word.w2);
    put_bits(io.texel_i_i, pipe * kC, kC, f.word.texel_i);
    put_bits(io.texel_j_i, pipe * kC, kC, f.word.texel_j);
    put_bits(io.u_i, pipe * layout_.uv_bits, layout_.uv_bits, f.word.filter.u);
    put_bits(io.v_i, pipe * layout_.uv_bits, layout_.uv_bits, f.word.filter.v);
    put_bits(io.lod_i, pipe * layout_.lod_bits, layout_.lod_bits, f.word.filter.lod);
    put_bits(io.x_i, pipe * kC, kC, f.x);
    put_bits(io.y_i, pipe * kC, kC, f.y);
    put_bits(io.last_i, pipe, 1, s.last[position] ? 1 : 0);
  }

  // Streams the frame into `board` (none: a pass that is cut off) from cycle
  // 0, until every fragment is out (or a hang), or until cycle `stop` when
  // stop >= 0.
  void stream(Scoreboard* board, Cycle stop) {
    Model& io = model_.io();
    const model::MicroArchParams& m = params_.microarchitecture;
    std::vector<PipeState> state(static_cast<std::size_t>(pipes_));
    memory_.emplace(host_, params_);
    TextureMemory& memory = *memory_;
    std::int64_t expected = 0;
    for (const PipeStimulus& s : stimulus())
      expected += static_cast<std::int64_t>(s.fragments.size());
    std::int64_t delivered = 0;
    Cycle last_output = 0;
    constexpr int kC = PortLayout::kCoordBits;
    for (Cycle c = 0;; ++c) {
      if (stop >= 0 && c >= stop) return;
      if (stop < 0 && delivered >= expected) break;
      if (c - last_output > options_.stall_limit) {
        error("no fragment left the pipeline for " + std::to_string(options_.stall_limit) +
              " cycles (cycle " + std::to_string(c) + ", " + std::to_string(delivered) + " of " +
              std::to_string(expected) + " out)");
        break;
      }
      // Inputs of cycle c.
      for (int i = 0; i < pipes_; ++i) {
        PipeState& st = state[static_cast<std::size_t>(i)];
        const PipeStimulus& s = stimulus()[static_cast<std::size_t>(i)];
        // A state change is due before the next fragment: its writes, and
        // no triangle or fragment of the draw it opens.
        const bool changing =
            st.next_fragment < s.fragments.size() && st.changes < s.draw[st.next_fragment];
        if (changing && c >= st.free) {
          put_write(i, host_.changes[st.changes].writes[st.write]);
        } else {
          put_bits(io.cfg_valid_i, i, 1, 0);
        }
        bool tri_valid = false;
        if (st.next_triangle < s.triangles.size() &&
            s.draw[s.triangles[st.next_triangle].first] <= st.changes &&
            std::max(s.offers[s.triangles[st.next_triangle].first], st.not_before) <= c) {
          if (!st.triangle_loaded) {
            load_triangle(i, s.triangles[st.next_triangle].triangle);
            st.triangle_loaded = true;
          }
          tri_valid = true;
        }
        put_bits(io.tri_valid_i, i, 1, tri_valid ? 1 : 0);
        bool frag_valid = false;
        if (!changing && st.next_fragment < s.fragments.size() &&
            std::max(s.offers[st.next_fragment], st.not_before) <= c) {
          if (!st.fragment_loaded) {
            load_fragment(i, st.next_fragment);
            st.fragment_loaded = true;
          }
          frag_valid = true;
        }
        put_bits(io.frag_valid_i, i, 1, frag_valid ? 1 : 0);
        std::uint64_t word = 0;
        const bool respond = memory.response(c, i, word);
        put_bits(io.resp_valid_i, i, 1, respond ? 1 : 0);
        put_bits(io.req_ready_i, i, 1, memory.ready(c, i) ? 1 : 0);
        if (respond) {
          put_bits(io.resp_data_i, i * layout_.word_bits, layout_.word_bits,
                   static_cast<std::int64_t>(word));
        }
        const bool ready =
            tlm::pattern_event(static_cast<std::uint64_t>(m.seed), tlm::sink_stream(i),
                               static_cast<std::uint64_t>(c), m.sink_ready_probability);
        put_bits(io.out_ready_i, i, 1, ready ? 1 : 0);
      }
      model_.settle();
      // Requests of cycle c, all pipes' together; a request the memory takes
      // later waits with its ready low, and a memory of latency 1 answers in
      // the same cycle.
      for (int i = 0; i < pipes_; ++i) {
        if (unsigned_bits(io.req_valid_o, i, 1) == 0) continue;
        const auto address = static_cast<std::uint64_t>(
            unsigned_bits(io.req_addr_o, i * PortLayout::kAddrBits, PortLayout::kAddrBits));
        try {
          memory.offer(c, i, address);
        } catch (const std::out_of_range& e) {
          error("pipe " + std::to_string(i) + ": " + e.what());
          return;
        }
      }
      memory.present(c);
      bool again = false;
      for (int i = 0; i < pipes_; ++i) {
        const int ready = memory.ready(c, i) ? 1 : 0;
        if (static_cast<int>(unsigned_bits(io.req_ready_i, i, 1)) != ready) {
          put_bits(io.req_ready_i, i, 1, ready);
          again = true;
        }
        std::uint64_t word = 0;
        if (unsigned_bits(io.resp_valid_i, i, 1) == 0 && memory.response(c, i, word)) {
          put_bits(io.resp_valid_i, i, 1, 1);
          put_bits(io.resp_data_i, i * layout_.word_bits, layout_.word_bits,
                   static_cast<std::int64_t>(word));
          again = true;
        }
      }
      if (again) model_.settle();
      // Transfers at the edge that ends cycle c.
      for (int i = 0; i < pipes_; ++i) {
        PipeState& st = state[static_cast<std::size_t>(i)];
        if (unsigned_bits(io.tri_valid_i, i, 1) != 0 && unsigned_bits(io.tri_ready_o, i, 1) != 0) {
          ++st.next_triangle;
          st.triangle_loaded = false;
        }
        if (unsigned_bits(io.frag_valid_i, i, 1) != 0 &&
            unsigned_bits(io.frag_ready_o, i, 1) != 0) {
          ++st.next_fragment;
          st.fragment_loaded = false;
          st.free = std::max(st.free, c + 1);
        }
        if (unsigned_bits(io.cfg_valid_i, i, 1) != 0 && unsigned_bits(io.cfg_ready_o, i, 1) != 0) {
          if (++st.write == host_.changes[st.changes].writes.size()) {
            ++st.changes;
            st.write = 0;
            st.free = c + 1;
            st.not_before = c + 1;
          }
        }
        if (board != nullptr) {
          // Every stage's accepts of the cycle, against the TLM's stamps.
          const auto accepts = unsigned_bits(io.accept_o, i * 6, 6);
          for (int stage = 0; stage < kComparedStages; ++stage) {
            if ((accepts >> stage) & 1) board->observe_accept(i, static_cast<Stage>(stage), c);
          }
        }
        if (unsigned_bits(io.out_valid_o, i, 1) != 0 && unsigned_bits(io.out_ready_i, i, 1) != 0) {
          FragmentResult r;
          r.code = unsigned_bits(io.code_o, i * layout_.output_bits, layout_.output_bits);
          r.flags = static_cast<int>(unsigned_bits(io.flags_o, i * 4, 4));
          r.x = static_cast<int>(unsigned_bits(io.x_o, i * kC, kC));
          r.y = static_cast<int>(unsigned_bits(io.y_o, i * kC, kC));
          r.sink = c;
          if (board != nullptr) {
            board->observe(i, r);
            if (observed_ != nullptr) observed_->push_back(r);
          }
          ++delivered;
          last_output = c;
          result_.cycles = c + 1;
        }
      }
      model_.tick();
      memory.retire(c);
    }
    result_.fragments = delivered;
    result_.memory_requests = memory.requests();
  }

  const model::HostStream& host_;
  model::Params params_;
  PortLayout layout_;
  HarnessOptions options_;
  Scoreboard& scoreboard_;
  std::vector<FragmentResult>* observed_;
  int pipes_;
  std::vector<model::StateWrite> initial_writes_;
  ClockedModel<Model> model_;
  std::optional<TextureMemory> memory_;
  HarnessResult result_;
};

}  // namespace bm::tb
