gst_dep = dependency('gstreamer-1.0', version : '>= 1.20')
gstbase_dep = dependency('gstreamer-base-1.0')
gstvideo_dep = dependency('gstreamer-video-1.0')
libm_dep = meson.get_compiler('c').find_library('m', required : false)

# The metas and the attitude event: a small shared library, so that applications
# and other elements can read what turbinenav attaches.
meta_headers = files(
  '../include/turbinenav/gstturbinenavmeta.h',
  '../include/turbinenav/gstturbinenavtruthmeta.h',
  '../include/turbinenav/gstturbinenavattitude.h',
)
install_headers(meta_headers, subdir : 'turbinenav-1.0/turbinenav')

meta_lib = shared_library('turbinenav-meta-1.0',
  'meta/gstturbinenavmeta.c',
  'meta/gstturbinenavtruthmeta.c',
  'meta/gstturbinenavattitude.c',
  'meta/meta_common.c',
  include_directories : public_inc,
  dependencies : [gst_dep, gstvideo_dep, libm_dep],
  c_args : ['-DG_LOG_DOMAIN="turbinenav-meta"'],
  version : meson.project_version(),
  install : true)

meta_dep = declare_dependency(link_with : meta_lib,
  include_directories : public_inc,
  dependencies : [gst_dep, gstvideo_dep])

pkgconfig = import('pkgconfig')
pkgconfig.generate(meta_lib,
  name : 'turbinenav-meta-1.0',
  description : 'Buffer metas and events of the turbinenav GStreamer plugin',
  subdirs : ['turbinenav-1.0'],
  requires : ['gstreamer-1.0', 'gstreamer-video-1.0'])

plugin_dir = get_option('plugin_dir')
if plugin_dir == ''
  plugin_dir = gst_dep.get_variable(pkgconfig : 'pluginsdir')
endif

gst_plugin = shared_module('gstturbinenav',
  'plugin.cpp',
  'mavlinksink/gstmavlinksink.cpp',
  'turbinenav/gstturbinenav.cpp',
  'turbinenav/settings.cpp',
  'turbinesrc/gstturbinesrc.cpp',
  'turbinesrc/scene_script.cpp',
  include_directories : include_directories('common'),
  dependencies : [core_dep, meta_dep, gst_dep, gstbase_dep, gstvideo_dep, dependency('threads')],
  cpp_args : ['-DPACKAGE="turbinenav"'],
  install : true,
  install_dir : plugin_dir)

# Tests and examples run against the plugin in the build tree.
gst_test_env = environment()
gst_test_env.set('GST_PLUGIN_PATH', meson.current_build_dir())
gst_test_env.set('GST_REGISTRY', meson.project_build_root() / 'gst-test-registry.bin')
