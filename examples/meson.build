executable('turbinenav-render', 'render_scene.cpp', dependencies : [core_dep])
executable('turbinenav-demo', 'demo.cpp', dependencies : [core_dep])
