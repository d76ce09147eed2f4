// PipelineJson: a headless script, the steps the GUI did ("Save pipeline") or a regression run
// (`hairdig run pipeline.json`); each step is one CLI subcommand with its arguments:
//   {"format": "hairdig-pipeline", "version": 1,
//    "steps": [{"command": "synth", "args": ["hairstyle", "--preset", "wavy", "--out", "a.hair"]}]}
// Commands are non-empty strings, args an array of strings; unknown keys are rejected with
// their JSON path (InputError naming the file). Writes are atomic.
#pragma once

#include "model/Document.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace hairdig {

class JsonCursor;

std::vector<PipelineStep> readPipelineJson(const std::string& path);
// Throws std::invalid_argument for a step with an empty command.
void writePipelineJson(const std::string& path, const std::vector<PipelineStep>& steps);

// The "steps" array alone, for documents that embed a pipeline (projects).
nlohmann::ordered_json pipelineToJson(const std::vector<PipelineStep>& steps);
std::vector<PipelineStep> pipelineFromJson(const JsonCursor& array);

}  // namespace hairdig
