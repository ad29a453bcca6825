#pragma once
// `precision --maps DIR`: where a point's error is. Per point (a folder named
// after its label) and scene: the signed error fixed - float in output LSBs
// as a diverging-colour PNG (blue below the reference, white exact, red
// above; grey where no surface is drawn), the same as a PFM of LSBs (0
// outside the surface), the coverage mask as a PNG (255 on the surface), and
// one SVG per point that shows the scenes' maps beside a colour bar with its
// values (the legend) and a histogram of the pooled error.
#include <string>
#include <vector>

#include "bm/cli/image_io.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/precision.hpp"

namespace bm::cli {

class OutputSet;

// The colour of a signed error e on a scale of +-scale LSBs (scale >= 1):
// white at 0, saturated blue at -scale and below, red at +scale and above.
Rgb8 diverging_colour(int error, int scale);

// The signed error image of one scene: fixed - reference on covered pixels.
struct SignedErrorMap {
  golden::Grid<int> error;  // LSBs; 0 where not covered
  golden::Grid<std::uint8_t> covered;
};
SignedErrorMap signed_error_map(const model::CodeImage& fixed, const model::CodeImage& reference,
                                const golden::Grid<std::uint8_t>& covered);

// A folder name for a point's label: letters, digits and ".=-_+" kept, every
// other character '_' ("base" stays "base").
std::string map_folder_name(const std::string& label);

// The files of one point under dir/<folder>/: <scene>-error.png,
// <scene>-error.pfm and <scene>-mask.png per scene ('/' in a scene name
// becomes '-'), and maps.svg. Their paths, in that order.
std::vector<std::string> error_map_paths(const std::string& dir, const std::string& label,
                                         const std::vector<model::StudyScene>& scenes);

// Writes them into `files` for one evaluated point (its SceneResult::codes
// kept), the colour scale being the point's largest error (at least 1 LSB).
void write_error_maps(OutputSet& files, const std::string& dir, const std::string& label,
                      const std::vector<model::StudyScene>& scenes, const model::PointResult& r,
                      int output_bits);

}  // namespace bm::cli
