#include "app/frame_options_cli.h"

#include "app/cli_checks.h"

namespace sulci {

void FrameOptionsCli::add_to(CLI::App* app) {
  app->add_option("--width", width, "Image width in pixels (1 to 16384; default 1280)")
      ->check(decimal_integer());
  app->add_option("--height", height, "Image height in pixels (1 to 16384; default 720)")
      ->check(decimal_integer());
  app->add_option("--view", view, "Camera preset: oblique (as the paper's Fig. 1) or top");
  app->add_option("--field", field,
                  "Colour field: stress (largest compressive stress), height, energy, contact");
  app->add_option("--range", range,
                  "Colour range: physical (default: 0 to 2 x the flat layer's value, marked on "
                  "the bar; height +-0.25 h), percentile (the data's 2nd to 98th), or lo:hi");
  app->add_flag("--tile", tile, "Draw the periodic cell 2 x 2");
  app->add_flag("--no-colorbar", no_color_bar, "Leave out the colour bar");
  app->add_flag("--no-caption", no_caption, "Leave out the step / lambda / energy caption");
  app->add_flag("--no-sides", no_sides,
                "Leave out the block's cut side faces and base (drawn by default, as in the "
                "paper's Fig. 1)");
}

bool FrameOptionsCli::resolve(FrameOptions* out, std::string* error) const {
  FrameOptions o;
  if (width < 1 || width > 16384 || height < 1 || height > 16384) {
    *error = "--width/--height = " + std::to_string(width) + " x " + std::to_string(height) +
             " is invalid: allowed 1 to 16384 pixels per side";
    return false;
  }
  o.width = width;
  o.height = height;
  if (!parse_camera_preset(view, &o.view)) {
    *error = "--view = \"" + view + "\" is invalid: allowed oblique or top";
    return false;
  }
  if (!parse_surface_field(field, &o.settings.field)) {
    *error = "--field = \"" + field + "\" is invalid: allowed stress, height, energy or contact";
    return false;
  }
  if (!range.empty() && !parse_color_range(range, &o.settings)) {
    *error = "--range = \"" + range +
             "\" is invalid: allowed physical, percentile, or lo:hi with finite numbers lo < hi";
    return false;
  }
  o.settings.tile = tile;
  o.settings.color_bar = !no_color_bar;
  o.settings.caption = !no_caption;
  o.settings.sides = !no_sides;
  *out = o;
  return true;
}

}  // namespace sulci
