# The browser test's second scene (explorer_test.py, check_copies): 200 scattered boxes
# in front of the camera, more than the page's node panel lists (8 of each node's
# copies); the box under the picture's centre is one of the copies not listed.
format: 1
output: {width: 320, height: 180, samples: 1}
camera: {position: [0, 0, 6], fov: 60}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
lights:
  - {type: point, position: [3, 4, 6], intensity: 30}
nodes:
  - name: dots
    shape: box
    scatter: {count: 200, seed: 7, within: [[-2, -1.2, -1], [2, 1.2, 1]], scale: [0.3, 0.5]}
