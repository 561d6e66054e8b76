# Run at build time (cmake -P) after the program is built: writes the man page quatray.1
# from the program's own --help texts, so the page lists exactly the options it takes.
#   -DQUATRAY=<program> -DOUT=<quatray.1> -DVERSION=<x.y.z>
set(commands render animate assemble explain export compare check serve)

function(help_of out)
  execute_process(COMMAND "${QUATRAY}" ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "quatray ${ARGN} --help failed")
  endif()
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

string(TIMESTAMP today "%Y-%m-%d" UTC)
set(page ".TH QUATRAY 1 \"${today}\" \"quatray ${VERSION}\" \"User Commands\"
.SH NAME
quatray \\- ray-traced pictures of 3D rotations done with quaternions
.SH SYNOPSIS
.B quatray
.I command
.RI [ options ]
.I scene
.br
.B quatray --help
|
.B --version
.SH DESCRIPTION
quatray reads a scene file (YAML or JSON) that places objects whose orientations are
quaternions, axis-angle pairs, Euler angles or matrices, composed through a parent/child
hierarchy, traces them with Embree and writes images (PNG directly; JPEG, TIFF, EXR and
other formats through OpenImageIO), animations, GIFs and MP4s, and meshes of a posed
scene (PLY, OBJ) for other programs.
Quaternions are written scalar first, [w, x, y, z]; angles are degrees; a rotation by q
maps v to q v q\\(ha-1, and \"A, then B\" is q_B q_A.
A glTF model (.gltf, .glb) given instead of a scene is shown with a camera, lights and a floor,
playing its first animation, or the one
.B --animation NAME
names; its skins deform its meshes.
.PP
The scene format is described in
.I /usr/share/doc/quatray/scene-format.md
(or the installed prefix's share/doc/quatray); example and lecture scenes are in
.IR share/quatray/scenes .
.SH COMMANDS
")
foreach(command IN LISTS commands)
  help_of(text ${command})
  string(APPEND page ".SS ${command}\n.nf\n${text}.fi\n")
endforeach()
string(APPEND page ".SH LABELS
A label's text may show values of the moment drawn:
.B {t:.2f}
(an expression of t, frame, fps and the scene's parameters, here with 2 decimals) or a
node query:
.BR q(NODE) ,
.BR local_q(NODE) ,
.BR angle(NODE) ,
.BR axis(NODE) ,
.BR euler(NODE,\\ XYZ) ,
.BR matrix(NODE) ,
.BR pos(NODE) ;
.B {{
and
.B }}
are literal braces. A text may be a map of languages,
.BR \"{en:\\ ...,\\ uk:\\ ...}\" ;
.B --lang CODE
picks one (default: the scene's output.lang, else each label's first).
.PP
.B quatray explain
prints each node's rotations, then one line per label,
.BR labels[K]\\ =\\ \"TEXT\" ;
with
.B --json
it prints one JSON object, {\"time\", \"nodes\", \"labels\"}, every number with 17
significant digits.
.SH EXIT STATUS
.TP
.B 0
success
.TP
.B 1
a failure while running: an image or mesh that could not be written, images that differ
.RB ( compare ,
.BR check ),
missing frames
.RB ( assemble )
.TP
.B 2
a usage error or a scene error (reported as FILE:LINE:COL: error: ...); nothing is written
.SH ENVIRONMENT
.TP
.B QUATRAY_OIIO_MODULE
path of libquatray_oiio.so, the OpenImageIO module (default: beside the program, then
\\&../lib/quatray from it)
.TP
.B QUATRAY_EMBREE_CONFIG
appended to Embree's device configuration (e.g. isa=avx2)
.TP
.B QUATRAY_MEMORY_BYTES
the memory budget scenes are checked against before building (default: the machine's)
.SH SIGNALS
SIGINT or SIGTERM stops a still, and the loading and building of any command, at once
(nothing is written before then); an animation between tiles (an export between
instances): finished frames stay and nothing partial is written. A second one ends the
process at once.
.SH SLIDES
.B quatray render SCENE \\-o figure.pdf
(or .svg) writes a page of the image's size in pixels: the picture, embedded losslessly,
with the labels as vector text; \\-\\-labels\\-only FILE.pdf|FILE.svg writes the label layer
alone on a transparent page.
.SH SERVE
.B quatray serve SCENE
listens on 127.0.0.1:8642 (\\-\\-host, \\-\\-port; 0 picks a free port), prints its URL and
answers GET /, /render.png?t=T&width=W&height=H&samples=N&set.NAME=VALUE (the PNG
.B render
writes), /explain.json?t=T&set.NAME=VALUE (what
.B explain \\-\\-json
prints), /api/params and /events (Server-Sent Events: changed, error). Bad queries get
400, a scene that does not load 422, other paths 404. SIGINT or SIGTERM stops it with
status 0 (share/doc/quatray/serve.md).
.SH SEE ALSO
.B quatray-farm submit --help
for rendering an animation as a Slurm job array (share/doc/quatray/render-farm.md).
")
file(WRITE "${OUT}" "${page}")
