#pragma once
// Loading a scene file (YAML or JSON, format 1) into the plain scene description
// (scene/scene.hpp). The stages, in order, each named with its functions:
//
//  1. Reading the text: load_scene reads the file (input_file: regular files of bounded
//     size only), yaml_events turns it into libyaml's events with their FILE:LINE:COL
//     and the alias budget, value_reader reads typed values from them (numbers, vectors,
//     colours, keywords), every problem going to Diagnostics.
//  2. The sections: loader.cpp walks the top level; load_settings (output, camera,
//     background, lights, animation, check), load_library (materials, shapes),
//     load_nodes (the hierarchy), load_rotation (rotate), load_motion (spin, keys), load_many
//     (scatter, instances: instances_csv), load_labels, load_import (glTF nodes and
//     animations: gltf_document). Files named by the scene are resolved and checked
//     against its ReadAccess (input_file) where they are named.
//  3. Resolving: names of shapes, materials and label anchors become indices once the
//     whole file is read; node names are filled into their messages; then every message
//     is thrown at once as SceneError, in file order.
//
// model_scene builds the quick-look scene around a glTF model on top of this (the
// command line decides when to use it). Labels' markup and fonts are checked at the end
// of stage 2 by the checker the caller gives (LoadOptions::check_labels: overlay/labels,
// for commands that draw), their errors among the rest; mesh contents when geometry is
// built (docs/scene-format.md, "Errors").

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray {

class Diagnostics;

/// Hears of a problem that does not stop the scene loading (a compiler-style line,
/// "FILE: warning: ..."): skin weights that do not sum to 1, morph targets not drawn.
using WarningSink = std::function<void(const std::string& line)>;

struct LoadOptions {
  /// Folders besides the scene's own that it may read files from (--allow-path); the
  /// environment's QUATRAY_ALLOW_PATHS adds more (load/input_file.hpp).
  std::vector<std::string> allowed_folders;
  /// --set NAME=VALUE, in order: new values for the scene's parameters.
  std::vector<std::string> sets;
  /// --fps: the fps expressions see (default: the scene's animation.fps, else 24).
  std::optional<double> fps;
  /// The labels' language (--lang); empty: the scene's output.lang, else each label's first.
  std::string language;
  /// Where warnings go; empty: stderr, one line each.
  WarningSink warn;
  /// Checks the labels once the file is read (overlay's check_labels, given by whoever
  /// draws them: loading does not depend on fonts), adding its errors to the loader's so
  /// that they come in file order; `values_ready`: no other error, so labels showing
  /// values can be worked out. Empty: labels are not checked.
  std::function<void(const Scene&, Diagnostics&, bool values_ready)> check_labels;
};

/// Reads and checks a scene file. Throws UsageError for a --set the scene does not
/// take, and SceneError (every message, in file order,
/// as FILE:LINE:COL: error: ...) when the file cannot be read or has any problem.
Scene load_scene(const std::string& path, const LoadOptions& options = {});

/// The same for text already in memory; `path` names it in messages and anchors
/// relative mesh paths.
Scene load_scene_text(std::string text, const std::string& path, const LoadOptions& options = {});

}  // namespace quatray
