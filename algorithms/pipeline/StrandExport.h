// How every command writes its strand --out: the export options (--out-units, --out-up) and, for
// Alembic, the Unreal groom attributes the run can give: `guides` (simulation guide strands of
// the pipeline, e.g. capture's wisp centrelines) are appended as extra curves with groom_guide = 1
// (the strands get 0), and with a head whose mesh has UVs every curve gets groom_root_uv, the UV
// under its root (algorithms/common/GroomRootUV.h). Other formats hold no groom attributes: they
// get the strands only, exactly as saveHairstyle writes them.
#pragma once

#include "algorithms/pipeline/ImportArgs.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <string>

namespace hairdig {

// Written in world mm, y up (as the pipelines compute them), converted by the export options.
void writeStrandsOut(const std::string& path, const Hairstyle& strands, const ExportArgs& args,
                     const HeadModel* head = nullptr, const Hairstyle* guides = nullptr);

// The .abc groom attributes for `strands` followed by `guides`: groom_guide (when guides are
// given and not empty) and groom_root_uv (when the head mesh has UVs).
GroomAttributes groomAttributesFor(const Hairstyle& strandsAndGuides, std::size_t guideCount, const HeadModel* head);

}  // namespace hairdig
