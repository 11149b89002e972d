// protocol_source_spec.cpp: the spec side of the protocol sources (a rig run or a log) kinds: how
// each reads its keys, cuts the quick profile, names its tables and estimates its cost. It needs no
// solver: the spec fuzzer links it alone.
#include "pipeline/kinds/protocol_source.hpp"

#include "pipeline/kinds/experiment.hpp"
#include "pipeline/spec/read_options.hpp"
#include "pipeline/spec/spec.hpp"

namespace magpend {

using spec_detail::MapReader;
using spec_detail::Range;

void ReadProtocolSource(MapReader& m, const ExperimentSpec& s, ProtocolSource* src) {
  MapReader rig = m.TakeMap("rig");
  const bool has_logs = m.Has("logs");
  if (rig.present() == has_logs)
    m.Error("kind", "give either rig: {...} (the virtual rig runs the protocol) or logs: [...]");
  if (rig.present()) {
    src->rig = true;
    if (s.model != ModelKind::kCharges)
      rig.Error("seed", "the rig's magnet follows model 1's charge law: use model: 1");
  }
  if (auto v = rig.TakeInteger("seed", 0, 1L << 40)) src->seed = static_cast<std::uint64_t>(*v);
  src->bearing_friction_scale =
      rig.TakeNumber("bearing_friction_scale", src->bearing_friction_scale, Range{0, 100});
  if (auto v = rig.TakeBool("write_lvm")) src->write_lvm = *v;
  rig.Finish();
  if (has_logs) {
    src->rig = false;
    src->logs = spec_detail::ReadLogSources(m, s);
    if (src->logs.size() != 1 || src->logs[0].runs.size() > 1)
      m.Error("logs", "the protocol is one continuous log: give one source (one run)");
  }
  if (auto ids = m.TakeStringList("models")) {
    src->models = *ids;
    for (const auto& id : *ids)
      if (!spec_detail::ValidId(id))
        m.Error("models", std::string("'").append(id).append("' is not an experiment id"));
  }
}

}  // namespace magpend
