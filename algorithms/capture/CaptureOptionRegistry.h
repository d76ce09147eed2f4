// The capture option registry (chapter 3): the bools and numbers of CaptureOptions and its nested
// Options structs (selection, voting, synthesis with its helical detail, sketched examples, head
// fit, segmentation, orientation estimation, cover strands) under dotted keys
// ("synthesis.helical.minObservedShare"), with the headers' defaults, units and ranges.
// `hairdig capture --tune` / `--tune-list` go through it. Not registered: databaseMode and
// databaseList (--db), databaseOptions (they name the cached simulated databases: tuning them would
// silently mismatch the cache; see simulate-db).
#pragma once

namespace hairdig {

class OptionRegistry;
struct CaptureOptions;
struct HeadFitOptions;

void registerCaptureOptions(OptionRegistry& r, CaptureOptions& o);
// HeadFitter's options, relative to the current section ("headFit." above; the head-fit probe's
// HEADFIT_OPT uses them on their own).
void registerHeadFitOptions(OptionRegistry& r, HeadFitOptions& o);

}  // namespace hairdig
