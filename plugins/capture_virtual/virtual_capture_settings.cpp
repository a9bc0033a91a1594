#include "plugins/capture_virtual/virtual_capture_settings.hpp"

#include <numbers>

#include "engine/core/json_io.hpp"

namespace pdk::capture_virtual {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

params::Schema virtualCaptureSchema() {
  using namespace params;
  return {
      integer("part_count")
          .range(1, 500)
          .defaults(13)
          .inGroup("Pile")
          .withLabel("Parts in the bin")
          .withDoc("How many parts are dropped into the bin when the camera connects (and on "
                   "each refill)."),
      integer("seed")
          .withLabel("Random seed")
          .range(0, 2147483647)
          .defaults(0)
          .inGroup("Pile")
          .withDoc("Seeds the pile, the sensor noise and the injected faults; the same seed "
                   "gives the same frames. 0 uses the pipeline's seed."),
      real("drop_height")
          .withLabel("Drop height")
          .withUnit("m")
          .range(0.0, 1.0)
          .stepBy(0.01)
          .defaults(0.05)
          .inGroup("Pile")
          .withDoc("Gap between the top of the pile beneath a part and the part's lowest "
                   "possible point when it is released."),
      integer("drop_batch_size")
          .withLabel("Parts per drop batch")
          .range(1, 100)
          .defaults(8)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Parts released together; each batch lands before the next falls. More than "
                   "fit side by side over the bin are stacked in layers."),
      real("settle_max_time")
          .withLabel("Longest settle time")
          .withUnit("s")
          .range(0.1, 60)
          .defaults(4.0)
          .inGroup("Pile")
          .withDoc("Longest simulated time one settle may take; after it the pile is taken as "
                   "it is."),
      real("rest_linear_velocity")
          .withLabel("Rest speed")
          .withUnit("m/s")
          .range(1e-5, 1.0)
          .defaults(0.01)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("A part whose mean speed over the rest window is below this (and below the "
                   "angular limit) counts as at rest."),
      real("rest_angular_velocity")
          .withLabel("Rest turning rate")
          .withUnit("rad/s")
          .range(1e-4, 10.0)
          .defaults(0.1)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("A part whose mean turning rate over the rest window is below this counts "
                   "as at rest."),
      integer("rest_steps")
          .withLabel("Rest window")
          .range(1, 2400)
          .defaults(24)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Window, in 240 Hz steps, over which each part's mean speeds must stay below "
                   "the rest velocities, two windows running, for the pile to count as settled."),
      integer("physics_substeps")
          .withLabel("Physics substeps")
          .range(1, 16)
          .defaults(3)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Solver steps per 240 Hz step. 3 (720 Hz) keeps 2 mm sheet from ending up "
                   "inside sheet after impacts (1 in 24 piles of 50 did at 480 Hz); raise it for "
                   "thinner parts."),
      real("friction")
          .withLabel("Friction")
          .range(0.0, 2.0)
          .defaults(0.5)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Coulomb friction coefficient of parts and bin."),
      real("restitution")
          .withLabel("Restitution")
          .range(0.0, 1.0)
          .defaults(0.05)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Bounciness of impacts (0: none)."),
      choice("collision_shape", {"auto", "convex_hull", "voxel_boxes"})
          .withLabel("Collision shape")
          .defaults("auto")
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("How parts collide: one convex hull, or boxes that fill the part's volume "
                   "(right for sheet metal). auto picks boxes when the part fills less than 70 % "
                   "of its hull."),
      real("collision_voxel_size")
          .withLabel("Collision box size")
          .withUnit("mm")
          .range(0.1, 50)
          .defaults(1.0)
          .inGroup("Pile")
          .isAdvanced()
          .withDoc("Grid of the box decomposition; at most half the thinnest wall of the part."),
      real("noise_coefficient")
          .withLabel("Depth noise coefficient")
          .withUnit("1/m")
          .range(0.0, 0.01)
          .stepBy(1e-5)
          .defaults(2e-4)
          .inGroup("Sensor")
          .withDoc("Depth noise: sigma = k * z^2 (2e-4 gives 0.36 mm at 1.35 m); 0 for exact "
                   "depth."),
      real("grazing_angle_limit")
          .withLabel("Grazing angle limit")
          .withUnit("deg")
          .range(0.0, 90.0)
          .defaults(80.0)
          .inGroup("Sensor")
          .withDoc("Surfaces seen at a larger angle between normal and view ray give no "
                   "points."),
      real("projector_baseline")
          .withLabel("Projector baseline")
          .withUnit("m")
          .range(-1.0, 1.0)
          .inGroup("Sensor")
          .withDoc("Projector offset along the camera's +X axis; leave empty to use the cell "
                   "camera's projector_baseline."),
      real("ambient")
          .withLabel("Ambient light")
          .range(0.0, 1.0)
          .defaults(0.15)
          .inGroup("Sensor")
          .isAdvanced()
          .withDoc("Share of the grey image lit by ambient light rather than the projector."),
      real("gray_noise")
          .withLabel("Grey image noise")
          .withUnit("grey levels")
          .range(0.0, 50.0)
          .defaults(2.0)
          .inGroup("Sensor")
          .isAdvanced()
          .withDoc("Sigma of the grey-image noise."),
      real("acquisition_time_s")
          .withLabel("Acquisition time")
          .withUnit("s")
          .range(0.0, 10.0)
          .defaults(0.8)
          .inGroup("Sensor")
          .withDoc("Simulated exposure and transfer time reported with each frame."),
      real("resolution_scale")
          .withLabel("Resolution scale")
          .range(0.05, 2.0)
          .defaults(1.0)
          .inGroup("Sensor")
          .withDoc("Renders at this fraction of the cell camera's resolution (0.5: 640x512 for "
                   "a 1280x1024 camera), intrinsics scaled alike."),
      integer("render_threads")
          .withLabel("Render threads")
          .range(1, 64)
          .defaults(2)
          .inGroup("Performance")
          .isAdvanced()
          .withDoc("Threads that render a frame."),
      real("timeout_rate")
          .withLabel("Time-out rate")
          .range(0.0, 1.0)
          .defaults(0.0)
          .inGroup("Faults")
          .withDoc("Probability that a capture fails with a timeout (fault injection)."),
      real("trigger_timeout_s")
          .withLabel("Trigger time-out")
          .withUnit("s")
          .range(0.1, 60.0)
          .defaults(2.0)
          .inGroup("Faults")
          .isAdvanced()
          .withDoc("Time limit named in an injected timeout."),
      boolean("refill_when_empty")
          .withLabel("Refill when empty")
          .defaults(false)
          .inGroup("Pile")
          .withDoc("Drop a new pile of part_count parts when the bin is empty and nothing is "
                   "held."),
  };
}

Result<VirtualCaptureSettings> parseVirtualCaptureSettings(const nlohmann::json& params) {
  json_io::Reader in(params, "VirtualCapture");
  VirtualCaptureSettings s;
  s.drop.count = in.optional("part_count").integer(13);
  s.seed = in.optional("seed").integer(0);
  s.drop.dropHeight = in.optional("drop_height").number(0.05);
  s.drop.batchSize = in.optional("drop_batch_size").integer(8);
  s.physics.maxSettleSeconds = in.optional("settle_max_time").positive(4.0);
  s.physics.restLinearVelocity = in.optional("rest_linear_velocity").positive(0.01);
  s.physics.restAngularVelocity = in.optional("rest_angular_velocity").positive(0.1);
  s.physics.restSteps = in.optional("rest_steps").integer(24);
  s.physics.substeps = in.optional("physics_substeps").integer(3);
  s.physics.friction = in.optional("friction").number(0.5);
  s.physics.restitution = in.optional("restitution").number(0.05);
  s.collisionShape = in.optional("collision_shape").string("auto");
  s.collisionVoxelSize = in.optional("collision_voxel_size").positive(1.0) * 1e-3;
  s.noiseCoefficient = in.optional("noise_coefficient").number(2e-4);
  s.grazingAngleLimit = in.optional("grazing_angle_limit").number(80.0) * kDeg;
  if (in.has("projector_baseline") && !in.optional("projector_baseline").isNull())
    s.projectorBaseline = in.optional("projector_baseline").number(0);
  s.ambient = in.optional("ambient").number(0.15);
  s.grayNoise = in.optional("gray_noise").number(2.0);
  s.acquisitionSeconds = in.optional("acquisition_time_s").number(0.8);
  s.resolutionScale = in.optional("resolution_scale").positive(1.0);
  s.renderThreads = in.optional("render_threads").integer(2);
  s.timeoutRate = in.optional("timeout_rate").number(0.0);
  s.triggerTimeoutSeconds = in.optional("trigger_timeout_s").positive(2.0);
  s.refillWhenEmpty = in.optional("refill_when_empty").boolean(false);
  if (auto status = in.status(); !status)
    return fail(ErrorCode::InvalidParameter, status.error().message);

  const auto issues = params::validate(virtualCaptureSchema(), params, "VirtualCapture");
  if (!issues.empty()) return fail(ErrorCode::InvalidParameter, params::describe(issues));
  return s;
}

}  // namespace pdk::capture_virtual
