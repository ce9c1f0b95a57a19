// One campaign spread over several processes or cluster jobs: shard I of N runs every N-th
// point of the design, starting at point I (1-based, as SLURM_ARRAY_TASK_ID of --array=1-N),
// into the shared run cache and writes no dataset; the merge then reads every point from the
// cache, runs nothing, and gives the dataset the one-process campaign writes. The cache's
// per-run lock (campaign.cpp) keeps shards that share a cache from computing a point twice.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "calibrate/campaign.hpp"
#include "calibrate/campaign_design.hpp"

namespace vibcon::calibrate {

struct CampaignShard {
  int index = 1;  // 1 .. count
  int count = 1;
};

// "I/N" with N in [1, points] and I in [1, N]; InputError naming "shard" otherwise.
CampaignShard parse_campaign_shard(const std::string& text, std::size_t points);

// The design with only the shard's points: index - 1, index - 1 + count, ... (0-based), in order.
CampaignDesign shard_of(const CampaignDesign& design, const CampaignShard& shard);

// The points of a campaign run with cached_only that are not in the cache yet, in design order.
std::vector<RunRecord> unfinished_runs(const CampaignOutcome& outcome);

}  // namespace vibcon::calibrate
