#pragma once
// The SLAM back end's part of `sitewalk-bench slam`: loop closure on the full corridor
// route (with and without, fed the same sweeps in one run), save / load / localize with a
// kidnap, and a bounded-memory long run (--long-minutes M).
#include <QStringList>
#include <nlohmann/json.hpp>

namespace sitewalk::bench {

// Options read from `args`:
//   --backend-scene NAME   scene for the loop-closure and kidnap runs (default corridor)
//   --backend-seconds S    cap on the loop-closure run in simulated seconds (default 900)
//   --long-minutes M       also run the route in a loop for M simulated minutes
//   --report-every S       long run: print figures every S simulated seconds (default 60)
// Progress lines go to stderr; the figures come back as JSON.
nlohmann::json benchSlamBackend(const QStringList& args);

}  // namespace sitewalk::bench
