// Shard selection and the merge's check that every point has finished.
#include "calibrate/campaign_shard.hpp"

#include <charconv>
#include <stdexcept>

#include "core/input_error.hpp"

namespace vibcon::calibrate {

namespace {

// A whole positive decimal number, or 0 when the text is anything else.
int positive_integer(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return (ec == std::errc() && ptr == end && value > 0) ? value : 0;
}

}  // namespace

CampaignShard parse_campaign_shard(const std::string& text, std::size_t points) {
  const std::string allowed = "must be I/N with N in [1, " + std::to_string(points) +
                              "] (the campaign's points) and I in [1, N]";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("shard: \"" + text + "\" " + allowed);
  const int index = positive_integer(text.substr(0, slash));
  const int count = positive_integer(text.substr(slash + 1));
  if (index == 0 || count == 0 || index > count || static_cast<std::size_t>(count) > points)
    throw InputError("shard: \"" + text + "\" " + allowed);
  return {index, count};
}

CampaignDesign shard_of(const CampaignDesign& design, const CampaignShard& shard) {
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw std::logic_error("shard_of: shard outside 1..count");
  CampaignDesign part = design;
  part.points.clear();
  for (std::size_t i = static_cast<std::size_t>(shard.index - 1); i < design.points.size();
       i += static_cast<std::size_t>(shard.count))
    part.points.push_back(design.points[i]);
  return part;
}

std::vector<RunRecord> unfinished_runs(const CampaignOutcome& outcome) {
  std::vector<RunRecord> missing;
  for (const RunRecord& r : outcome.runs)
    if (r.status == RunStatus::NotRun) missing.push_back(r);
  return missing;
}

}  // namespace vibcon::calibrate
