core_sources = files(
  'scene/background.cpp',
  'scene/camera.cpp',
  'scene/ground_truth.cpp',
  'scene/lighting.cpp',
  'scene/noise_texture.cpp',
  'scene/renderer.cpp',
  'scene/scenario.cpp',
  'scene/scene.cpp',
  'scene/truth_csv.cpp',
  'scene/turbine_mesh.cpp',
  'scene/uav_parts.cpp',
  'vision/blade_axis.cpp',
  'vision/blades.cpp',
  'vision/convergence.cpp',
  'vision/detector.cpp',
  'vision/edges.cpp',
  'vision/geometry.cpp',
  'vision/grey.cpp',
  'vision/hub.cpp',
  'vision/lines.cpp',
  'vision/tower.cpp',
  'draw/annotate.cpp',
  'estimation/estimator.cpp',
  'estimation/range.cpp',
  'estimation/tower_edges.cpp',
  'estimation/yaw.cpp',
  'guidance/guidance.cpp',
  'nav/navigator.cpp',
  'sim/closed_loop.cpp',
  'sim/vehicle.cpp',
  'tracking/hub_tracker.cpp',
  'tracking/scalar_filter.cpp',
)

core_deps = [opencv_dep, eigen_dep]

turbinenav_core = static_library('turbinenav-core', core_sources,
  include_directories : public_inc,
  dependencies : core_deps,
  pic : true)

core_dep = declare_dependency(
  link_with : turbinenav_core,
  include_directories : public_inc,
  dependencies : core_deps)
