project('turbinenav', 'c', 'cpp',
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0.0',
  default_options : [
    'c_std=c11',
    'cpp_std=c++17',
    'warning_level=2',
    'buildtype=release',
    'b_ndebug=if-release',
  ])

opencv_dep = dependency('opencv4')
eigen_dep = dependency('eigen3')
glib_dep = dependency('glib-2.0')

public_inc = include_directories('include')

subdir('src')
subdir('gst')

subdir('examples')

if get_option('tests')
  subdir('tests')
endif
