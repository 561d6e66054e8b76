# The scene the browser test drives the explorer page with (explorer_test.py). A 90°
# field of view from z = 6: the hub fills the middle of the picture, where a click at
# the picture's centre lands; phi turns the hub about +Z, the arm spins 90° a second.
format: 1
params:
  phi: {value: 20, min: 0, max: 90, step: 1, label: "φ (degrees)"}
output: {width: 480, height: 270, samples: 4}
animation: {duration: 2, fps: 8}
camera: {position: [0, 0, 6], fov: 90}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.3
lights:
  - {type: point, position: [3, 4, 6], intensity: 30}
materials:
  hub: {color: [0.85, 0.18, 0.12], specular: 0.3}
  arm: {color: [0.12, 0.32, 0.85], specular: 0.3}
nodes:
  - name: hub
    shape: box
    scale: 1.6
    material: hub
    rotate: {axis: [0, 0, 1], angle: "=phi"}
  - name: arm
    translate: [-3.5, 0, 0]
    animate: {spin: {axis: [0, 0, 1], speed: 90}}
    children:
      - {name: tip, shape: sphere, translate: [0, 1.4, 0], scale: 0.4, material: arm}
labels:
  - {text: "φ = {phi:.0f}°, t = {t:.2f} s", at: [12, 10], size: 20, color: [0.05, 0.05, 0.08]}
  # Two languages: the page's switch picks one (English first, so by default).
  - {text: {en: "the hub turns", uk: "маточина обертається"}, at: [12, 236], size: 18,
     color: [0.05, 0.05, 0.08]}
