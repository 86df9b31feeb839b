# Generated scenes (src/ratatouille/sim/generator.py); do not edit by hand. Made with:
#   ratatouille scenes --split test --count 500 --out src/ratatouille/scenarios/generated_test.yaml
# Split test: seeds 30000000000..30000000499, one episode per scene; group = path family, name = SPLIT_INDEX_FAMILY_LAYOUT.
# Generator config: the defaults (GeneratorConfig())
# 500 scenes, people per scene: min 0, mean 4.9, max 19
# family: straight 112, polyline 163, scurve 117, circle 108
# layout: empty 17, standing 41, corridor 54, groups 50, crossing 42, along 40, head_on 41, head_on_group 42, crowd 49, mixed 124
# people: 1324 standing, 789 walkers, 342 crossing-circle; 336 aggressive; 250 scenes start off the path
# Schema: docs/simulator.md.
name: generated_test
scenarios:
  - name: test_000000_circle_groups
    group: circle
    path: {type: circle, diameter: 9.094, clockwise: false}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000000]
    static_positions: [[-3.5, 0.809], [-3.625, -0.264], [-2.633, 0.248]]
  - name: test_000001_straight_crowd
    group: straight
    path: {type: straight, length: 13.226}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000001]
    crowd_center: [7.575, 0.655]
    crowd_radius: 4.288
  - name: test_000002_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.647, 0.0], [9.726, -1.917], [11.218, 0.799], [10.525, 6.2]]}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000002]
    crowd_center: [10.185, 0.372]
    crowd_radius: 3.567
    start_offset: [0.087, -0.441]
  - name: test_000003_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.909, 0.0], [6.652, -4.303], [4.203, -8.062], [0.928, -5.766]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000003]
    static_positions: [[3.87, -3.543], [4.863, -3.042], [3.823, -2.373]]
    start_offset: [-0.488, 0.051]
  - name: test_000004_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.585, 0.0], [7.648, -2.747], [8.161, -7.068], [13.786, -8.166]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000004]
    walkers:
      - {start: [7.508, -3.179], goal: [-2.0, -0.19], via: [[7.049, -2.571], [3.771, -0.355], [2.946, -0.19]], aggressive: true, speed: 0.898}
  - name: test_000005_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.752, 0.0], [10.077, 2.002]]}
    static: 0
    regular: 5
    aggressive: 1
    seeds: [30000000005]
    crowd_center: [5.578, 0.728]
    crowd_radius: 4.09
    start_offset: [0.394, -0.072]
    walkers:
      - {start: [1.656, 3.879], goal: [5.799, -3.835], aggressive: false, speed: 0.897}
      - {start: [6.606, -4.556], goal: [1.982, 4.054], aggressive: false, speed: 0.989}
      - {start: [4.693, 3.788], goal: [8.151, -3.13], aggressive: false, speed: 0.865}
      - {start: [8.267, -3.979], goal: [4.446, 3.665], aggressive: false, speed: 0.877}
  - name: test_000006_circle_mixed
    group: circle
    path: {type: circle, diameter: 9.59, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000006]
    start_offset: [0.311, -0.277]
    walkers:
      - {start: [-4.284, 7.609], goal: [-1.993, -0.373], via: [[-3.615, 8.429], [-2.791, 9.094], [-1.849, 9.575], [-0.828, 9.853], [0.228, 9.915], [1.274, 9.759], [2.266, 9.392], [3.162, 8.829], [3.923, 8.093], [4.516, 7.218], [4.918, 6.239], [5.109, 5.198], [5.083, 4.141], [4.841, 3.111], [4.392, 2.153], [3.756, 1.307], [2.96, 0.61], [2.037, 0.092], [1.028, -0.227]], aggressive: false, speed: 0.939}
      - {start: [3.653, 1.572], goal: [-1.998, -0.119], via: [[3.015, 0.968], [2.276, 0.488], [1.466, 0.149], [0.609, -0.039]], aggressive: true, speed: 0.817}
      - {start: [3.574, 7.911], goal: [-2.001, 0.012], via: [[4.14, 7.106], [4.528, 6.201], [4.721, 5.235], [4.71, 4.25], [4.496, 3.289], [4.088, 2.393], [3.503, 1.6], [2.768, 0.945], [1.913, 0.457], [0.976, 0.155]], aggressive: false, speed: 0.62}
      - {start: [-2.295, 8.675], goal: [-2.006, 0.244], via: [[-1.46, 9.06], [-0.564, 9.267], [0.356, 9.289], [1.261, 9.123], [2.114, 8.777], [2.878, 8.265], [3.523, 7.608], [4.021, 6.835], [4.354, 5.964], [4.501, 5.056], [4.46, 4.137], [4.233, 3.245], [3.83, 2.418], [3.268, 1.69], [2.569, 1.091], [1.764, 0.646], [0.885, 0.375]], aggressive: false, speed: 0.75}
      - {start: [-1.666, 7.958], goal: [-2.025, 1.178], via: [[-1.003, 8.226], [-0.3, 8.357], [0.415, 8.345], [1.114, 8.192], [1.768, 7.902], [2.389, 7.455], [2.871, 6.925], [3.237, 6.311], [3.474, 5.636], [3.572, 4.928], [3.527, 4.214], [3.341, 3.523], [2.994, 2.841], [2.545, 2.284], [1.994, 1.828], [1.363, 1.491], [0.678, 1.286]], aggressive: false, speed: 0.75}
      - {start: [-1.371, 7.052], goal: [-2.044, 2.111], via: [[-0.369, 7.41], [0.692, 7.344], [1.642, 6.865], [2.081, 6.422], [2.554, 5.469], [2.612, 4.407], [2.247, 3.409], [1.518, 2.634], [0.543, 2.21]], aggressive: false, speed: 0.75}
  - name: test_000007_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.969, 0.0], [3.345, -0.016], [3.718, -0.063], [4.086, -0.142], [4.446, -0.251], [4.795, -0.39], [5.132, -0.557], [5.453, -0.753], [5.757, -0.975], [6.041, -1.221], [6.303, -1.491], [8.158, -3.565], [8.429, -3.847], [8.72, -4.11], [9.028, -4.352], [9.352, -4.572], [9.691, -4.769], [10.043, -4.941], [10.407, -5.089], [10.779, -5.21], [11.159, -5.305], [11.545, -5.374], [11.935, -5.415], [12.326, -5.429], [14.339, -5.429]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000007]
    start_offset: [-0.15, -0.27]
    walkers:
      - {start: [5.615, -0.896], goal: [15.839, -5.449], via: [[8.334, -3.777], [9.093, -4.419], [9.953, -4.919], [10.888, -5.257], [11.868, -5.428]], aggressive: false, speed: 0.664}
      - {start: [4.653, -0.651], goal: [15.839, -5.723], via: [[5.457, -1.12], [8.14, -3.97], [8.936, -4.644], [9.836, -5.167], [10.82, -5.523], [11.842, -5.701]], aggressive: false, speed: 0.527}
      - {start: [6.553, -1.338], goal: [15.839, -5.14], via: [[8.546, -3.552], [9.264, -4.162], [10.079, -4.637], [10.96, -4.957], [11.893, -5.12]], aggressive: true, speed: 0.406}
  - name: test_000008_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.983, 0.0], [3.591, 3.358]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000008]
    static_positions: [[1.353, 1.279], [4.562, 1.233], [2.093, 2.353], [4.885, 2.425]]
    start_offset: [-0.394, 0.469]
  - name: test_000009_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.378, 0.0], [10.164, -1.97], [11.554, 3.608]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000009]
    static_positions: [[2.122, -0.001], [3.981, -0.106], [7.997, -0.1], [11.062, 1.832]]
    walkers:
      - {start: [7.387, 0.507], goal: [-2.0, 1.233], via: [[6.551, 0.851], [5.285, 1.231]], aggressive: false, speed: 0.838}
      - {start: [7.632, 1.427], goal: [-2.0, 2.177], via: [[6.716, 1.804], [4.936, 2.177]], aggressive: true, speed: 0.838}
      - {start: [7.033, 2.538], goal: [5.51, -3.361], aggressive: false, speed: 0.902}
      - {start: [6.055, -4.178], goal: [7.742, 2.355], aggressive: true, speed: 0.953}
      - {start: [7.725, 3.712], goal: [5.875, -3.455], aggressive: false, speed: 0.766}
      - {start: [8.899, 2.592], goal: [3.709, -3.188], aggressive: false, speed: 0.787}
      - {start: [9.851, 3.688], goal: [3.692, -3.172], aggressive: true, speed: 0.757}
  - name: test_000010_straight_standing
    group: straight
    path: {type: straight, length: 7.964}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000010]
    static_positions: [[3.782, -1.709], [6.103, -0.04], [3.112, -0.007], [6.502, -2.308]]
  - name: test_000011_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.325, 0.0], [5.602, -3.585], [5.315, -7.208]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000011]
    static_positions: [[4.072, -4.748], [3.06, -4.853], [3.208, -5.937], [4.202, -5.858], [6.602, 0.608], [6.372, -0.486], [7.437, -0.75], [7.567, 0.385]]
  - name: test_000012_straight_mixed
    group: straight
    path: {type: straight, length: 7.264}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000012]
    static_positions: [[5.069, 2.475], [3.22, 1.189], [4.953, 0.028]]
    start_offset: [-0.369, 0.1]
    walkers:
      - {start: [4.038, -0.175], goal: [-2.0, -0.175], aggressive: false, speed: 0.86}
  - name: test_000013_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.049, 0.0], [3.327, -3.934], [6.715, -7.259]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000013]
    static_positions: [[1.455, 1.567], [2.03, -1.562], [2.492, 1.535], [5.277, -2.216]]
  - name: test_000014_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.591, 0.0], [3.879, 3.936]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000014]
    crowd_center: [3.99, 1.0]
    crowd_radius: 4.456
  - name: test_000015_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.871, 3.837], [6.84, 4.339]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000015]
    static_positions: [[0.968, 1.343], [1.656, -1.319], [2.285, 1.346]]
    start_offset: [-0.221, 0.35]
    walkers:
      - {start: [4.595, 4.071], goal: [-1.5, 0.016], via: [[3.666, 3.954], [2.894, 3.704], [3.951, 0.11], [3.183, 0.016]], aggressive: false, speed: 0.962}
  - name: test_000016_straight_along
    group: straight
    path: {type: straight, length: 10.81}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000016]
    walkers:
      - {start: [4.631, 0.109], goal: [12.31, 0.109], aggressive: false, speed: 0.565}
  - name: test_000017_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.164, 0.0], [1.547, 0.014], [1.928, 0.056], [2.304, 0.126], [2.675, 0.223], [3.037, 0.348], [3.389, 0.498], [3.729, 0.674], [4.055, 0.875], [4.366, 1.099], [4.66, 1.345], [4.934, 1.611], [5.189, 1.898], [5.421, 2.202], [5.631, 2.523], [5.816, 2.858], [5.977, 3.205], [6.504, 4.467], [6.665, 4.806], [6.859, 5.127], [7.083, 5.428], [7.336, 5.705], [7.614, 5.957], [7.916, 6.18], [8.238, 6.372], [8.577, 6.532], [8.93, 6.658], [9.294, 6.749], [9.665, 6.804], [10.04, 6.823], [11.12, 6.823]]}
    static: 4
    regular: 4
    aggressive: 0
    seeds: [30000000017]
    static_positions: [[3.138, 2.14], [5.501, -0.113], [3.797, 2.559], [6.374, 0.847]]
    crowd_center: [6.118, 4.689]
    crowd_radius: 4.916
  - name: test_000018_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.733, 0.0], [3.129, 0.013], [3.523, 0.053], [3.914, 0.119], [4.299, 0.21], [4.678, 0.327], [5.048, 0.47], [5.408, 0.636], [5.755, 0.826], [6.09, 1.039], [6.409, 1.274], [6.712, 1.529], [6.998, 1.804], [7.264, 2.098], [7.51, 2.408], [7.735, 2.734], [7.938, 3.075], [8.117, 3.428], [8.273, 3.793], [8.404, 4.167], [8.51, 4.549], [8.59, 4.937], [8.644, 5.329], [8.672, 5.725], [8.673, 6.121], [8.648, 6.517], [8.597, 6.91], [8.548, 7.299], [8.528, 7.692], [8.538, 8.084], [8.577, 8.475], [8.646, 8.862], [8.744, 9.242], [8.87, 9.615], [9.024, 9.976], [9.204, 10.325], [9.41, 10.659], [9.641, 10.977], [9.896, 11.277], [10.172, 11.556], [10.468, 11.814], [10.783, 12.049], [11.115, 12.259], [11.461, 12.444], [11.821, 12.602], [12.191, 12.733], [12.57, 12.836], [12.956, 12.909], [13.347, 12.954], [13.739, 12.968], [15.708, 12.968]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000018]
    static_positions: [[6.786, -0.43], [5.954, -1.042], [6.917, -1.373]]
    start_offset: [0.257, -0.492]
    walkers:
      - {start: [5.692, 7.681], goal: [11.779, 8.757], aggressive: true, speed: 0.714}
      - {start: [8.277, 7.059], goal: [-2.0, 0.299], via: [[8.371, 6.135], [8.33, 5.241], [8.146, 4.356], [7.821, 3.506], [7.369, 2.731], [6.798, 2.033], [6.125, 1.436], [5.356, 0.949], [4.529, 0.596], [3.654, 0.378]], aggressive: false, speed: 0.974}
  - name: test_000019_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.597, 0.0], [2.989, -0.016], [3.379, -0.065], [3.763, -0.145], [4.14, -0.257], [4.505, -0.4], [4.858, -0.572], [5.196, -0.773], [5.515, -1.001], [5.815, -1.255], [6.093, -1.532], [6.347, -1.832], [6.576, -2.151], [6.777, -2.488], [6.95, -2.841], [7.093, -3.207], [7.648, -4.819], [7.788, -5.157], [7.97, -5.476], [8.189, -5.77], [8.444, -6.034], [8.728, -6.266], [9.04, -6.46], [9.372, -6.614], [9.722, -6.726], [10.082, -6.793], [10.448, -6.816], [11.476, -6.816]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000019]
    static_positions: [[6.704, -2.649], [9.139, -2.787], [3.242, -1.898], [7.396, -4.59], [3.005, 0.134], [7.78, -5.272]]
  - name: test_000020_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.221, 0.0], [3.842, 3.982]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000020]
    start_offset: [0.026, -0.066]
    walkers:
      - {start: [4.406, 0.33], goal: [-2.0, -0.215], via: [[3.58, -0.215]], aggressive: false, speed: 0.973}
  - name: test_000021_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 6.928, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000021]
    walkers:
      - {start: [2.768, 4.906], goal: [-2.009, 0.284], via: [[3.051, 4.127], [3.118, 3.32], [2.977, 2.523], [2.624, 1.773], [2.101, 1.155], [1.419, 0.684], [0.657, 0.413]], aggressive: false, speed: 0.715}
      - {start: [2.074, 4.325], goal: [-2.034, 1.16], via: [[2.231, 3.717], [2.213, 3.089], [2.023, 2.49], [1.674, 1.968], [1.194, 1.563], [0.62, 1.306]], aggressive: false, speed: 0.715}
      - {start: [1.243, 4.037], goal: [-2.06, 2.035], via: [[1.357, 3.284], [1.051, 2.586], [0.419, 2.159]], aggressive: true, speed: 0.715}
  - name: test_000022_straight_crossing
    group: straight
    path: {type: straight, length: 5.297}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000022]
    start_offset: [-0.151, 0.224]
    walkers:
      - {start: [2.77, 4.469], goal: [5.216, -4.257], aggressive: true, speed: 0.803}
      - {start: [4.801, -5.381], goal: [2.093, 4.279], aggressive: false, speed: 0.949}
      - {start: [1.828, 6.221], goal: [4.798, -4.374], aggressive: false, speed: 0.993}
      - {start: [6.018, -7.056], goal: [2.785, 4.473], aggressive: false, speed: 0.859}
      - {start: [1.757, 8.217], goal: [5.251, -4.247], aggressive: false, speed: 0.948}
      - {start: [5.621, -9.183], goal: [1.865, 4.215], aggressive: false, speed: 0.841}
  - name: test_000023_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.555, 0.0], [9.991, 1.897], [10.976, -3.666], [15.381, -4.944]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000023]
    static_positions: [[6.279, 1.723], [7.91, -0.5], [7.46, 2.256], [9.061, -0.005], [11.619, 0.375], [11.88, -0.847], [9.324, -2.049]]
    start_offset: [0.188, -0.1]
  - name: test_000024_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.604, 0.0], [1.977, 0.027], [2.343, 0.106], [2.694, 0.236], [3.023, 0.415], [3.323, 0.639], [3.589, 0.903], [3.814, 1.202], [3.994, 1.53], [4.127, 1.881], [4.473, 3.044], [4.608, 3.416], [4.786, 3.77], [5.003, 4.102], [5.258, 4.405], [5.546, 4.678], [5.863, 4.914], [6.206, 5.113], [6.57, 5.27], [6.95, 5.383], [7.34, 5.452], [7.735, 5.475], [10.244, 5.475]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000024]
    walkers:
      - {start: [4.753, 3.703], goal: [11.744, 5.475], via: [[5.322, 4.466], [6.082, 5.041], [6.97, 5.385]], aggressive: false, speed: 0.61}
      - {start: [3.919, 2.15], goal: [11.744, 5.751], via: [[4.187, 3.05], [4.592, 3.979], [5.224, 4.753], [6.044, 5.335], [7.01, 5.674]], aggressive: false, speed: 0.475}
      - {start: [4.671, 2.843], goal: [11.744, 5.228], via: [[5.016, 3.671], [5.551, 4.342], [6.262, 4.857], [7.07, 5.153]], aggressive: true, speed: 0.592}
  - name: test_000025_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.613, 0.0], [2.987, -0.021], [3.357, -0.085], [3.717, -0.19], [4.063, -0.335], [4.391, -0.518], [4.695, -0.737], [4.973, -0.989], [5.22, -1.271], [5.434, -1.579], [5.612, -1.91], [5.918, -2.565], [6.1, -2.91], [6.313, -3.236], [6.555, -3.54], [6.826, -3.821], [7.121, -4.074], [7.439, -4.298], [7.777, -4.492], [8.132, -4.652], [8.5, -4.779], [8.879, -4.87], [9.264, -4.925], [9.653, -4.943], [12.393, -4.943]]}
    static: 0
    regular: 4
    aggressive: 1
    seeds: [30000000025]
    crowd_center: [5.117, 0.066]
    crowd_radius: 4.883
    start_offset: [0.496, 0.131]
  - name: test_000026_circle_corridor
    group: circle
    path: {type: circle, diameter: 8.116, clockwise: false}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000026]
    static_positions: [[2.283, 2.705], [4.98, 1.617], [5.3, 2.711], [2.601, 3.676], [5.491, 3.815], [5.471, 4.812]]
  - name: test_000027_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.825, 0.0], [2.219, -0.02], [2.609, -0.081], [2.991, -0.182], [3.36, -0.321], [3.713, -0.497], [4.046, -0.709], [4.355, -0.954], [4.637, -1.229], [4.89, -1.533], [5.11, -1.86], [5.296, -2.208], [5.444, -2.574], [5.554, -2.953], [5.625, -3.341], [5.655, -3.734], [5.695, -4.119], [5.793, -4.493], [5.948, -4.848], [6.155, -5.174], [6.411, -5.465], [6.708, -5.713], [7.039, -5.912], [7.398, -6.058], [7.774, -6.147], [8.16, -6.177], [9.744, -6.177]]}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [30000000027]
    crowd_center: [5.228, -4.179]
    crowd_radius: 3.751
    start_offset: [-0.197, -0.006]
  - name: test_000028_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.724, 0.0], [5.538, -5.838]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000028]
    start_offset: [-0.086, -0.178]
    walkers:
      - {start: [6.378, -9.165], goal: [-2.0, 0.373], via: [[5.136, -0.26], [3.994, 0.373]], aggressive: false, speed: 0.727}
      - {start: [7.319, -9.099], goal: [-2.0, 1.313], via: [[6.145, -0.684], [5.249, 1.142], [3.664, 1.313]], aggressive: true, speed: 0.727}
      - {start: [8.271, -9.117], goal: [-2.0, 2.254], via: [[7.087, -0.624], [5.762, 1.933], [3.717, 2.254]], aggressive: false, speed: 0.727}
  - name: test_000029_circle_head_on
    group: circle
    path: {type: circle, diameter: 7.517, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000029]
    start_offset: [-0.303, -0.334]
    walkers:
      - {start: [-3.367, 4.64], goal: [-2.007, 0.223], via: [[-3.024, 5.483], [-2.474, 6.208], [-1.754, 6.766], [-0.915, 7.118], [0.002, 7.24], [0.904, 7.121], [1.745, 6.771], [2.466, 6.215], [3.018, 5.492], [3.364, 4.65], [3.481, 3.748], [3.359, 2.846], [3.007, 2.006], [2.451, 1.287], [1.726, 0.736], [0.884, 0.391]], aggressive: true, speed: 0.848}
      - {start: [-2.953, 2.022], goal: [-2.008, 0.278], via: [[-3.302, 2.847], [-3.426, 3.734], [-3.315, 4.623], [-2.978, 5.453], [-2.437, 6.167], [-1.73, 6.717], [-0.904, 7.064], [0.001, 7.186], [0.89, 7.068], [1.717, 6.724], [2.427, 6.177], [2.971, 5.466], [3.311, 4.637], [3.426, 3.749], [3.306, 2.861], [2.961, 2.035], [2.413, 1.326], [1.7, 0.784], [0.871, 0.445]], aggressive: false, speed: 0.896}
      - {start: [2.763, 6.056], goal: [-2.004, 0.11], via: [[3.251, 5.29], [3.532, 4.425], [3.585, 3.508], [3.407, 2.616], [3.012, 1.798], [2.423, 1.104], [1.672, 0.577], [0.82, 0.26]], aggressive: false, speed: 0.766}
  - name: test_000030_straight_mixed
    group: straight
    path: {type: straight, length: 6.23}
    static: 2
    regular: 1
    aggressive: 4
    seeds: [30000000030]
    static_positions: [[3.391, 2.518], [2.733, 1.565]]
    crowd_center: [4.324, -0.895]
    crowd_radius: 3.882
    start_offset: [-0.399, 0.23]
    walkers:
      - {start: [3.783, 0.093], goal: [7.73, 0.093], aggressive: true, speed: 0.538}
      - {start: [2.587, -0.294], goal: [7.73, -0.294], aggressive: true, speed: 0.367}
  - name: test_000031_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.49, -5.496]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000031]
    walkers:
      - {start: [3.638, -7.953], goal: [-2.0, 0.375], via: [[4.283, -1.007], [3.98, 0.375]], aggressive: true, speed: 0.635}
      - {start: [4.571, -8.187], goal: [-2.0, 1.325], via: [[5.266, -0.699], [3.64, 1.325]], aggressive: false, speed: 0.635}
  - name: test_000032_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.398, 0.0], [4.195, -5.564], [6.909, -7.782]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000032]
    walkers:
      - {start: [4.728, -0.077], goal: [8.022, -8.791], via: [[4.266, -4.871], [4.364, -5.802]], aggressive: false, speed: 0.692}
      - {start: [5.186, -1.025], goal: [8.076, -8.724], via: [[4.372, -4.787], [4.351, -5.68]], aggressive: true, speed: 0.389}
      - {start: [3.139, -0.065], goal: [8.029, -8.782], via: [[5.127, -0.065], [5.181, -0.696], [4.34, -4.583], [4.19, -5.589]], aggressive: true, speed: 0.615}
  - name: test_000033_circle_along
    group: circle
    path: {type: circle, diameter: 8.97, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000033]
    start_offset: [0.079, -0.056]
    walkers:
      - {start: [4.549, 4.155], goal: [1.498, -0.11], via: [[4.509, 5.167], [4.247, 6.146], [3.776, 7.043], [3.118, 7.813], [2.307, 8.419], [1.381, 8.831], [0.388, 9.029], [-0.625, 9.003], [-1.607, 8.753], [-2.509, 8.293], [-3.288, 7.645], [-3.904, 6.842], [-4.328, 5.922], [-4.539, 4.931], [-4.525, 3.918], [-4.288, 2.933], [-3.84, 2.025], [-3.202, 1.238], [-2.406, 0.611], [-1.492, 0.175], [-0.504, -0.048]], aggressive: true, speed: 0.668}
  - name: test_000034_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.736, clockwise: false}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [30000000034]
    static_positions: [[0.453, 1.47], [2.394, -0.289], [3.524, 1.447], [1.059, 2.386], [3.484, 3.552], [2.072, 5.29], [0.382, 3.372], [0.418, 6.023], [-1.901, 5.533]]
    start_offset: [-0.167, -0.005]
    walkers:
      - {start: [0.16, 5.104], goal: [-1.982, -0.459], via: [[1.205, 4.829], [2.043, 4.197], [2.59, 3.264], [2.736, 2.193], [2.469, 1.178], [1.817, 0.316], [0.883, -0.228], [-0.125, -0.38]], aggressive: true, speed: 0.657}
  - name: test_000035_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.818, 0.0], [6.821, -4.32], [10.802, -4.703], [9.385, -8.444]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000035]
    static_positions: [[3.625, -2.228], [6.11, -0.825], [4.076, -2.835], [6.601, -1.436], [4.541, -3.44], [7.068, -2.235], [8.531, -3.035], [8.724, -5.914]]
    walkers:
      - {start: [10.618, -5.087], goal: [-1.5, -0.036], via: [[10.158, -4.677], [7.191, -4.392], [6.428, -3.818], [4.16, -0.555], [3.468, -0.036]], aggressive: false, speed: 0.958}
  - name: test_000036_circle_head_on
    group: circle
    path: {type: circle, diameter: 4.205, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000036]
    walkers:
      - {start: [-0.322, 3.793], goal: [-2.016, 0.285], via: [[0.487, 3.754], [1.187, 3.349], [1.626, 2.669], [1.705, 1.863], [1.408, 1.111], [0.799, 0.577], [-0.022, 0.38]], aggressive: true, speed: 0.79}
      - {start: [-1.423, 4.158], goal: [-1.979, -0.495], via: [[-0.336, 4.58], [0.824, 4.463], [1.805, 3.833], [2.393, 2.826], [2.461, 1.662], [1.994, 0.594], [1.094, -0.146], [-0.007, -0.401]], aggressive: true, speed: 0.915}
      - {start: [0.514, 3.919], goal: [-2.008, 0.118], via: [[1.207, 3.552], [1.702, 2.918], [1.886, 2.155], [1.737, 1.365], [1.287, 0.722], [0.595, 0.312]], aggressive: false, speed: 0.941}
  - name: test_000037_straight_corridor
    group: straight
    path: {type: straight, length: 14.757}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000037]
    static_positions: [[2.833, 1.35], [3.514, -1.385], [4.042, 1.352], [4.73, -1.312], [5.175, 1.336], [5.81, -1.335], [6.385, 1.307], [6.957, -1.271], [7.536, 1.419], [8.06, -1.351], [8.634, 1.366], [9.165, -1.39]]
  - name: test_000038_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.508, 0.0], [7.292, -2.61], [8.111, -7.874], [5.13, -9.333]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000038]
    walkers:
      - {start: [6.911, -1.391], goal: [-2.0, 0.374], via: [[5.687, 0.278]], aggressive: true, speed: 0.829}
      - {start: [7.549, -0.717], goal: [-2.0, 1.28], via: [[7.028, 0.045], [5.383, 1.28]], aggressive: false, speed: 0.829}
      - {start: [8.317, -0.236], goal: [-2.0, 2.186], via: [[7.794, 0.529], [6.349, 1.97], [4.485, 2.186]], aggressive: false, speed: 0.829}
  - name: test_000039_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.358, 0.0], [2.748, 0.013], [3.136, 0.052], [3.52, 0.117], [3.899, 0.208], [4.271, 0.323], [4.635, 0.464], [4.988, 0.628], [5.33, 0.816], [5.658, 1.026], [5.972, 1.257], [6.269, 1.509], [6.549, 1.781], [6.81, 2.07], [7.051, 2.377], [7.271, 2.698], [7.469, 3.034], [7.644, 3.382], [7.795, 3.742], [7.922, 4.11], [8.024, 4.486], [8.1, 4.868], [8.151, 5.255], [8.405, 7.849], [8.47, 8.229], [8.591, 8.595], [8.764, 8.939], [8.986, 9.255], [9.252, 9.534], [9.556, 9.772], [9.891, 9.962], [10.251, 10.101], [10.627, 10.185], [11.012, 10.214], [13.685, 10.214]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000039]
    static_positions: [[11.424, 7.382], [10.823, 8.251], [10.184, 7.335]]
  - name: test_000040_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.163, -5.232]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000040]
    static_positions: [[0.804, -2.45]]
  - name: test_000041_circle_groups
    group: circle
    path: {type: circle, diameter: 5.693, clockwise: false}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000041]
    static_positions: [[3.334, 1.589], [4.341, 1.737], [4.192, 2.761], [3.132, 2.594]]
  - name: test_000042_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.042, 0.0], [1.612, 4.5], [3.462, 6.335]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000042]
    start_offset: [-0.383, 0.258]
    walkers:
      - {start: [5.676, 8.09], goal: [-2.0, -0.313], via: [[2.233, 4.676], [3.935, 0.856], [3.819, -0.313]], aggressive: false, speed: 0.946}
      - {start: [3.948, 6.923], goal: [-2.0, 0.075], via: [[1.898, 4.89], [1.789, 4.015], [3.618, 0.627]], aggressive: false, speed: 0.634}
  - name: test_000043_circle_mixed
    group: circle
    path: {type: circle, diameter: 9.183, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000043]
    start_offset: [-0.085, 0.279]
    walkers:
      - {start: [-1.79, -9.216], goal: [-1.991, 0.412], via: [[-0.794, -9.486], [0.236, -9.545], [1.241, -9.393], [2.207, -9.031], [3.079, -8.478], [3.817, -7.757], [4.382, -6.913], [4.767, -5.956], [4.946, -4.939], [4.912, -3.908], [4.669, -2.921], [4.222, -1.991], [3.593, -1.174], [2.808, -0.504], [1.916, -0.017], [0.927, 0.28]], aggressive: false, speed: 0.752}
      - {start: [-2.1, -10.16], goal: [-1.97, 1.404], via: [[-0.895, -10.475], [0.349, -10.533], [1.577, -10.331], [2.684, -9.903], [3.73, -9.228], [4.614, -8.351], [5.296, -7.308], [5.729, -6.204], [5.939, -4.977], [5.889, -3.732], [5.582, -2.525], [5.061, -1.46], [4.298, -0.475], [3.348, 0.329], [2.305, 0.896], [1.113, 1.255]], aggressive: true, speed: 0.752}
      - {start: [-2.705, -10.987], goal: [-1.948, 2.397], via: [[-1.299, -11.413], [0.166, -11.533], [1.624, -11.343], [3.009, -10.85], [4.177, -10.139], [5.251, -9.135], [6.09, -7.928], [6.656, -6.572], [6.924, -5.126], [6.894, -3.759], [6.564, -2.327], [5.94, -0.996], [5.05, 0.174], [3.934, 1.131], [2.736, 1.791], [1.332, 2.224]], aggressive: false, speed: 0.752}
      - {start: [4.375, -3.103], goal: [1.499, 0.063], via: [[4.592, -4.069], [4.598, -5.059], [4.392, -6.028], [3.986, -6.931], [3.396, -7.727], [2.65, -8.379], [1.784, -8.855], [0.834, -9.137], [-0.154, -9.21], [-1.134, -9.071], [-2.063, -8.727], [-2.896, -8.192], [-3.597, -7.493], [-4.133, -6.66], [-4.478, -5.732], [-4.619, -4.751], [-4.547, -3.763], [-4.266, -2.814], [-3.79, -1.946], [-3.14, -1.2], [-2.345, -0.609], [-1.442, -0.201], [-0.474, 0.005]], aggressive: false, speed: 0.646}
      - {start: [2.901, -1.081], goal: [1.5, -0.004], via: [[3.573, -1.768], [4.086, -2.58], [4.417, -3.482], [4.552, -4.433], [4.484, -5.392], [4.216, -6.316], [3.76, -7.162], [3.137, -7.893], [2.374, -8.478], [1.506, -8.89], [0.571, -9.11], [-0.391, -9.13], [-1.334, -8.946], [-2.218, -8.569], [-3.003, -8.015], [-3.655, -7.309], [-4.144, -6.482], [-4.449, -5.571], [-4.555, -4.614], [-4.458, -3.658], [-4.163, -2.744], [-3.682, -1.912], [-3.039, -1.199], [-2.259, -0.637], [-1.378, -0.25], [-0.437, -0.058]], aggressive: false, speed: 0.458}
  - name: test_000044_circle_corridor
    group: circle
    path: {type: circle, diameter: 8.513, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000044]
    static_positions: [[3.734, -0.117], [2.149, -2.36], [4.488, -0.809], [4.98, -1.776], [2.791, -3.265], [5.494, -2.922]]
    start_offset: [0.402, 0.328]
  - name: test_000045_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.139, 0.0], [1.52, 0.019], [1.898, 0.078], [2.267, 0.174], [2.625, 0.307], [2.968, 0.476], [3.292, 0.679], [3.593, 0.914], [3.869, 1.179], [4.116, 1.47], [4.333, 1.784], [4.516, 2.119], [4.704, 2.447], [4.936, 2.746], [5.207, 3.009], [5.513, 3.232], [5.846, 3.41], [6.201, 3.539], [6.571, 3.618], [6.948, 3.645], [9.146, 3.645]]}
    static: 2
    regular: 2
    aggressive: 0
    seeds: [30000000045]
    static_positions: [[4.631, 3.869], [5.661, 3.688]]
    crowd_center: [3.682, -0.038]
    crowd_radius: 3.846
    walkers:
      - {start: [8.417, 7.897], goal: [5.994, -0.941], aggressive: false, speed: 0.736}
  - name: test_000046_straight_along
    group: straight
    path: {type: straight, length: 9.789}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000046]
    start_offset: [0.034, -0.369]
    walkers:
      - {start: [5.073, 0.104], goal: [11.289, 0.104], aggressive: false, speed: 0.321}
  - name: test_000047_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.804, 0.0], [7.572, 2.383], [9.586, 6.656], [15.084, 5.518]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000047]
    start_offset: [0.466, -0.447]
    walkers:
      - {start: [6.131, 0.997], goal: [16.531, 5.106], via: [[7.64, 2.317], [9.346, 5.89], [9.766, 6.507]], aggressive: false, speed: 0.506}
  - name: test_000048_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.609, 0.0], [1.982, 0.027], [2.346, 0.106], [2.696, 0.236], [3.024, 0.415], [3.322, 0.639], [3.586, 0.903], [3.81, 1.202], [4.698, 2.584], [4.921, 2.897], [5.175, 3.185], [5.456, 3.447], [5.762, 3.679], [6.089, 3.88], [6.435, 4.047], [6.796, 4.178], [7.168, 4.273], [7.547, 4.331], [7.931, 4.35], [10.421, 4.35]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000048]
    start_offset: [0.138, 0.414]
    walkers:
      - {start: [-0.364, 3.622], goal: [7.676, -1.676], aggressive: false, speed: 0.936}
      - {start: [8.677, -1.392], goal: [0.069, 4.279], aggressive: false, speed: 0.777}
      - {start: [-1.479, 4.399], goal: [7.696, -1.646], aggressive: false, speed: 0.94}
      - {start: [9.628, -2.418], goal: [-0.114, 4.001], aggressive: false, speed: 0.918}
  - name: test_000049_straight_standing
    group: straight
    path: {type: straight, length: 8.918}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000049]
    static_positions: [[7.54, 1.515], [3.919, 1.222], [3.804, 0.155], [2.393, -1.511], [7.087, -2.222]]
  - name: test_000050_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 4.241, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000050]
    start_offset: [0.071, -0.273]
    walkers:
      - {start: [-2.045, 3.543], goal: [-1.98, -0.466], via: [[-1.2, 4.305], [-0.138, 4.609], [0.982, 4.41], [1.898, 3.734], [2.417, 2.722], [2.432, 1.585], [1.941, 0.559], [1.044, -0.141], [-0.035, -0.374]], aggressive: false, speed: 0.887}
      - {start: [-2.75, 4.083], goal: [-1.939, -1.352], via: [[-1.586, 5.104], [-0.088, 5.499], [1.32, 5.231], [2.569, 4.315], [3.278, 2.939], [3.299, 1.391], [2.627, -0.004], [1.403, -0.953], [0.003, -1.261]], aggressive: true, speed: 0.887}
  - name: test_000051_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.629, 0.0], [6.493, -4.975], [9.82, -8.798]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000051]
    start_offset: [0.181, 0.027]
    walkers:
      - {start: [11.381, -3.538], goal: [4.027, -9.231], aggressive: false, speed: 0.805}
      - {start: [3.21, -9.508], goal: [11.209, -3.316], aggressive: true, speed: 0.737}
  - name: test_000052_straight_crowd
    group: straight
    path: {type: straight, length: 7.292}
    static: 0
    regular: 1
    aggressive: 4
    seeds: [30000000052]
    crowd_center: [2.834, -0.67]
    crowd_radius: 3.971
    start_offset: [-0.358, -0.228]
  - name: test_000053_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.908, 0.0], [3.297, 0.021], [3.682, 0.084], [4.058, 0.187], [4.421, 0.331], [4.766, 0.512], [5.09, 0.729], [5.388, 0.98], [5.658, 1.262], [5.896, 1.571], [6.1, 1.903], [6.266, 2.256], [6.394, 2.624], [6.653, 3.524], [6.774, 3.894], [6.921, 4.254], [7.094, 4.602], [7.291, 4.938], [7.511, 5.258], [7.754, 5.562], [8.018, 5.847], [8.302, 6.113], [8.604, 6.358], [8.923, 6.581], [9.257, 6.78], [9.605, 6.954], [9.964, 7.104], [10.332, 7.227], [10.709, 7.324], [11.092, 7.393], [11.478, 7.435], [11.867, 7.449], [13.928, 7.449]]}
    static: 15
    regular: 0
    aggressive: 0
    seeds: [30000000053]
    static_positions: [[4.218, 2.0], [6.511, 0.048], [7.238, 1.101], [4.951, 2.847], [7.673, 2.156], [7.925, 3.054], [5.406, 4.374], [5.902, 5.46], [8.56, 4.258], [6.461, 6.193], [7.193, 6.913], [9.38, 5.108], [8.103, 7.656], [9.079, 8.346], [10.499, 5.807]]
    start_offset: [0.178, 0.326]
  - name: test_000054_circle_corridor
    group: circle
    path: {type: circle, diameter: 7.618, clockwise: true}
    static: 15
    regular: 0
    aggressive: 0
    seeds: [30000000054]
    static_positions: [[0.469, -8.963], [-0.024, -6.268], [-0.644, -8.861], [-1.78, -8.616], [-1.122, -6.038], [-2.709, -8.119], [-3.868, -7.225], [-2.005, -5.232], [-4.466, -6.301], [-4.848, -5.295], [-2.525, -4.18], [-5.145, -3.995], [-5.047, -2.871], [-2.299, -3.044], [-4.666, -1.652]]
  - name: test_000055_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.919, 3.999]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000055]
    start_offset: [-0.492, 0.35]
    walkers:
      - {start: [4.247, 7.35], goal: [-2.0, -0.396], via: [[4.382, 0.679], [3.718, -0.396]], aggressive: false, speed: 0.628}
  - name: test_000056_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.555, 0.0], [1.925, 0.025], [2.289, 0.101], [2.638, 0.225], [2.968, 0.395], [3.271, 0.609], [3.542, 0.862], [3.777, 1.15], [3.97, 1.467], [4.118, 1.807], [4.219, 2.164], [4.27, 2.531], [4.271, 2.902], [4.198, 3.994], [4.187, 4.377], [4.204, 4.761], [4.25, 5.141], [4.324, 5.518], [4.426, 5.888], [4.555, 6.249], [4.71, 6.6], [4.891, 6.938], [5.097, 7.262], [5.326, 7.57], [5.578, 7.86], [5.85, 8.13], [6.142, 8.379], [6.451, 8.606], [6.777, 8.809], [7.117, 8.988], [7.469, 9.14], [7.831, 9.267], [8.202, 9.365], [8.579, 9.436], [8.96, 9.479], [9.344, 9.493], [11.136, 9.493]]}
    static: 14
    regular: 0
    aggressive: 0
    seeds: [30000000056]
    static_positions: [[2.828, 3.746], [5.48, 4.47], [2.88, 5.36], [5.733, 5.482], [3.457, 7.084], [6.088, 6.32], [4.206, 8.466], [6.691, 7.093], [5.376, 9.646], [7.545, 7.65], [7.065, 10.487], [8.52, 8.01], [8.594, 10.826], [9.549, 8.144]]
  - name: test_000057_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.325, 0.0], [3.418, -3.092], [1.676, -6.15], [4.603, -10.238]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000057]
  - name: test_000058_circle_head_on
    group: circle
    path: {type: circle, diameter: 4.6, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000058]
    start_offset: [0.086, 0.422]
    walkers:
      - {start: [-0.066, -4.288], goal: [-2.012, -0.222], via: [[0.713, -4.157], [1.399, -3.715], [1.838, -3.058], [1.99, -2.283], [1.815, -1.486], [1.355, -0.844], [0.682, -0.43]], aggressive: true, speed: 0.932}
      - {start: [-2.459, -3.279], goal: [-1.983, 0.435], via: [[-1.819, -4.222], [-0.842, -4.809], [0.292, -4.93], [1.371, -4.564], [2.196, -3.777], [2.614, -2.717], [2.547, -1.578], [2.007, -0.574], [1.095, 0.11], [0.01, 0.348]], aggressive: false, speed: 0.945}
      - {start: [1.516, -4.372], goal: [-1.986, 0.356], via: [[2.235, -3.565], [2.555, -2.556], [2.433, -1.482], [1.88, -0.553], [0.995, 0.066], [-0.044, 0.271]], aggressive: false, speed: 0.91}
  - name: test_000059_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.339, 0.0], [5.381, -5.722], [2.244, -9.383], [-0.002, -6.073]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000059]
    walkers:
      - {start: [1.032, -7.411], goal: [-2.0, -0.104], via: [[2.111, -9.001], [5.053, -5.944], [5.172, -5.158], [4.312, -0.434], [3.762, -0.104]], aggressive: false, speed: 0.897}
      - {start: [1.805, -6.81], goal: [-2.0, -1.081], via: [[2.887, -8.405], [1.777, -8.266], [4.218, -5.371], [3.355, -0.631], [3.781, -1.081]], aggressive: false, speed: 0.897}
      - {start: [2.595, -6.234], goal: [-2.0, -2.058], via: [[3.679, -7.832], [1.016, -7.652], [3.529, -4.72], [3.26, -5.565], [2.396, -0.817], [3.791, -2.058]], aggressive: false, speed: 0.897}
  - name: test_000060_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.094, 0.0], [6.609, 3.399]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000060]
    static_positions: [[1.506, 1.377], [3.361, 2.131], [5.68, 0.466], [4.157, 2.903], [6.324, 1.217], [4.9, 3.551], [7.127, 1.993]]
    start_offset: [0.424, 0.341]
    walkers:
      - {start: [6.624, 3.278], goal: [-1.5, -0.097], via: [[3.247, 0.013], [2.258, -0.097]], aggressive: true, speed: 0.731}
  - name: test_000061_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.972, 0.0], [6.537, 2.787], [3.362, 6.142]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000061]
    static_positions: [[5.08, 6.027], [4.758, 5.026], [5.829, 4.725], [6.13, 5.699], [8.078, 1.362], [7.41, 0.667], [8.285, -0.114], [8.997, 0.784]]
  - name: test_000062_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.206, 0.0], [5.842, 3.989], [1.062, 6.781]]}
    static: 4
    regular: 4
    aggressive: 1
    seeds: [30000000062]
    static_positions: [[5.319, 0.313], [3.145, 2.49], [5.808, 1.47], [3.793, 3.426]]
    crowd_center: [5.925, 3.94]
    crowd_radius: 4.894
    start_offset: [0.012, 0.417]
  - name: test_000063_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.179, 0.0], [1.565, 0.023], [1.946, 0.09], [2.317, 0.202], [2.672, 0.356], [3.007, 0.551], [3.316, 0.783], [3.597, 1.05], [3.844, 1.348], [4.055, 1.673], [4.226, 2.02], [4.356, 2.384], [4.721, 3.638], [4.843, 3.996], [4.997, 4.341], [5.183, 4.67], [5.398, 4.981], [5.641, 5.27], [5.909, 5.537], [6.2, 5.777], [6.513, 5.99], [6.843, 6.173], [7.189, 6.325], [7.548, 6.445], [7.916, 6.531], [8.29, 6.583], [8.668, 6.6], [10.166, 6.6]]}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000063]
    crowd_center: [4.974, 4.722]
    crowd_radius: 3.777
  - name: test_000064_straight_groups
    group: straight
    path: {type: straight, length: 9.777}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000064]
    static_positions: [[6.007, 1.145], [6.389, 2.249], [5.287, 2.42], [5.08, 1.455], [2.969, -1.323], [2.326, -2.064], [3.176, -2.702], [3.792, -1.92]]
    start_offset: [0.279, -0.225]
  - name: test_000065_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.798, 0.0], [2.193, 0.013], [2.585, 0.053], [2.974, 0.119], [3.358, 0.211], [3.735, 0.329], [4.103, 0.471], [4.46, 0.638], [4.806, 0.829], [5.138, 1.042], [5.455, 1.277], [5.755, 1.533], [6.037, 1.809], [6.301, 2.103], [6.544, 2.414], [6.765, 2.74], [6.964, 3.081], [7.14, 3.434], [7.292, 3.798], [7.419, 4.172], [8.093, 6.401], [8.222, 6.758], [8.388, 7.099], [8.589, 7.421], [8.824, 7.719], [9.089, 7.991], [9.381, 8.233], [9.697, 8.443], [10.034, 8.617], [10.387, 8.756], [10.753, 8.855], [11.128, 8.916], [11.507, 8.936], [14.296, 8.936]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000065]
    start_offset: [0.209, 0.371]
    walkers:
      - {start: [6.284, 2.109], goal: [15.796, 8.95], via: [[6.84, 2.896], [7.261, 3.764], [8.126, 6.533], [8.561, 7.397], [9.213, 8.112], [10.033, 8.627], [10.96, 8.902]], aggressive: true, speed: 0.487}
      - {start: [3.402, 0.436], goal: [15.796, 9.137], via: [[4.303, 0.788], [5.125, 1.283], [5.855, 1.915], [6.466, 2.658], [6.943, 3.496], [7.857, 6.318], [8.266, 7.284], [8.92, 8.101], [9.776, 8.711], [10.773, 9.061]], aggressive: false, speed: 0.556}
      - {start: [4.507, 0.913], goal: [15.796, 9.154], via: [[5.299, 1.435], [5.986, 2.079], [6.561, 2.831], [7.001, 3.667], [7.886, 6.466], [8.32, 7.402], [8.988, 8.188], [9.852, 8.768], [10.847, 9.091]], aggressive: false, speed: 0.661}
  - name: test_000066_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.354, 0.0], [1.744, 0.017], [2.132, 0.067], [2.514, 0.15], [2.887, 0.265], [3.249, 0.412], [3.597, 0.589], [3.929, 0.796], [4.242, 1.03], [4.534, 1.29], [4.802, 1.574], [5.045, 1.88], [5.261, 2.205], [5.449, 2.548], [5.606, 2.905], [5.733, 3.275], [5.827, 3.654], [6.254, 5.754], [6.342, 6.125], [6.455, 6.49], [6.591, 6.847], [6.75, 7.195], [6.931, 7.531], [7.134, 7.855], [7.357, 8.165], [7.6, 8.459], [7.862, 8.737], [8.142, 8.998], [8.437, 9.24], [8.748, 9.461], [9.073, 9.663], [9.41, 9.842], [9.759, 9.999], [10.116, 10.133], [10.482, 10.244], [10.854, 10.331], [11.231, 10.393], [11.611, 10.43], [11.993, 10.442], [13.312, 10.442]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000066]
    walkers:
      - {start: [5.57, 2.115], goal: [-2.0, -0.315], via: [[5.012, 1.339], [4.298, 0.678], [3.485, 0.178], [2.573, -0.156], [1.628, -0.303]], aggressive: false, speed: 0.826}
  - name: test_000067_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.345, 0.0], [1.744, -0.022], [2.138, -0.089], [2.522, -0.2], [2.892, -0.353], [3.241, -0.546], [3.567, -0.778], [3.865, -1.044], [4.131, -1.342], [4.362, -1.668], [4.555, -2.018], [4.708, -2.387], [4.819, -2.771], [4.885, -3.165], [4.907, -3.564], [4.906, -5.764], [4.92, -6.149], [4.96, -6.532], [5.029, -6.911], [5.124, -7.285], [5.245, -7.65], [5.392, -8.006], [5.565, -8.351], [5.761, -8.682], [5.981, -8.999], [6.222, -9.299], [6.485, -9.581], [6.767, -9.844], [7.067, -10.085], [7.383, -10.305], [7.714, -10.502], [8.059, -10.674], [8.415, -10.822], [8.78, -10.944], [9.154, -11.039], [9.533, -11.107], [9.916, -11.149], [10.301, -11.162], [12.474, -11.162]]}
    static: 9
    regular: 1
    aggressive: 4
    seeds: [30000000067]
    static_positions: [[2.707, -4.71], [5.714, -4.15], [3.433, -3.294], [9.345, -12.953], [5.072, -7.286], [7.607, -8.652], [5.953, -11.15], [6.863, -11.631], [8.733, -9.361]]
    crowd_center: [5.611, -5.166]
    crowd_radius: 3.825
    start_offset: [-0.148, 0.322]
  - name: test_000068_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.062, 0.0], [7.63, 2.556]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000068]
    crowd_center: [3.835, 0.953]
    crowd_radius: 4.615
    start_offset: [0.494, 0.4]
  - name: test_000069_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.461, 0.0], [5.637, 2.762]]}
    static: 0
    regular: 1
    aggressive: 1
    seeds: [30000000069]
    crowd_center: [3.823, 0.742]
    crowd_radius: 4.008
    start_offset: [-0.118, 0.455]
    walkers:
      - {start: [5.699, 0.131], goal: [5.961, 4.244], aggressive: false, speed: 0.681}
      - {start: [4.325, 0.262], goal: [5.471, 4.276], via: [[5.218, 0.262]], aggressive: false, speed: 0.58}
  - name: test_000070_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.593, 0.0], [8.815, 2.909]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000070]
    static_positions: [[3.87, 0.179], [4.669, 0.233], [5.853, 2.135], [6.706, 3.423], [4.783, 2.126]]
    start_offset: [0.137, 0.356]
  - name: test_000071_straight_corridor
    group: straight
    path: {type: straight, length: 13.332}
    static: 16
    regular: 0
    aggressive: 0
    seeds: [30000000071]
    static_positions: [[2.431, 1.464], [2.906, -1.478], [3.334, 1.55], [3.752, -1.476], [4.121, 1.539], [4.605, -1.551], [5.034, 1.463], [5.427, -1.575], [5.798, 1.578], [6.334, -1.481], [6.772, 1.483], [7.176, -1.533], [8.001, -1.514], [8.432, 1.543], [8.868, -1.422], [9.347, 1.526]]
  - name: test_000072_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.938, 0.0], [3.286, 0.021], [3.629, 0.082], [3.962, 0.184], [4.281, 0.325], [4.581, 0.503], [4.858, 0.715], [5.108, 0.958], [6.147, 2.097], [6.408, 2.355], [6.694, 2.584], [7.003, 2.782], [7.33, 2.948], [7.673, 3.078], [8.027, 3.172], [8.39, 3.229], [8.756, 3.248], [10.373, 3.248]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000072]
    crowd_center: [7.124, 2.284]
    crowd_radius: 4.981
    start_offset: [0.095, -0.227]
  - name: test_000073_straight_along
    group: straight
    path: {type: straight, length: 11.677}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000073]
    walkers:
      - {start: [4.314, -0.039], goal: [13.177, -0.039], aggressive: true, speed: 0.662}
      - {start: [3.173, 0.299], goal: [13.177, 0.299], aggressive: false, speed: 0.368}
      - {start: [6.829, -0.168], goal: [13.177, -0.168], aggressive: true, speed: 0.413}
  - name: test_000074_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.453, 0.0], [2.837, -0.013], [3.218, -0.054], [3.595, -0.121], [3.967, -0.214], [4.331, -0.333], [4.686, -0.477], [5.03, -0.646], [5.362, -0.838], [5.679, -1.054], [5.98, -1.291], [6.264, -1.548], [6.529, -1.825], [6.774, -2.12], [6.998, -2.431], [7.199, -2.757], [7.377, -3.096], [7.531, -3.447], [7.66, -3.808], [7.795, -4.17], [7.964, -4.518], [8.166, -4.847], [8.4, -5.155], [8.662, -5.44], [8.95, -5.697], [9.262, -5.925], [9.595, -6.122], [9.945, -6.286], [10.309, -6.414], [10.684, -6.507], [11.067, -6.563], [11.453, -6.582], [14.372, -6.582]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000074]
    static_positions: [[10.871, -3.586], [11.091, -4.546]]
    start_offset: [-0.095, 0.134]
  - name: test_000075_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.478, 4.134], [7.38, 6.529], [9.451, 3.107]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000075]
    static_positions: [[2.295, 1.658], [5.169, 2.554], [2.247, 2.483], [3.961, 6.132], [5.784, 3.902]]
    start_offset: [0.214, -0.346]
  - name: test_000076_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.521, 0.0], [6.81, 5.4]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000076]
    walkers:
      - {start: [3.179, 5.812], goal: [8.425, 0.031], aggressive: false, speed: 0.852}
      - {start: [8.913, -0.356], goal: [3.254, 5.88], aggressive: true, speed: 0.89}
      - {start: [2.619, 6.964], goal: [8.691, 0.273], aggressive: true, speed: 0.914}
      - {start: [1.578, 7.525], goal: [8.399, 0.008], aggressive: false, speed: 0.906}
      - {start: [0.903, 8.418], goal: [8.473, 0.076], aggressive: false, speed: 0.97}
      - {start: [10.193, -2.515], goal: [2.881, 5.542], aggressive: false, speed: 0.967}
      - {start: [0.26, 9.494], goal: [8.656, 0.242], aggressive: false, speed: 0.936}
      - {start: [11.574, -2.922], goal: [3.436, 6.046], aggressive: true, speed: 0.77}
  - name: test_000077_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.936, 0.0], [8.637, 3.615]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000077]
    static_positions: [[6.485, 0.13], [7.295, 1.002]]
  - name: test_000078_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.235, 0.0], [3.614, -5.906]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000078]
    walkers:
      - {start: [2.87, -9.831], goal: [-2.0, -0.329], via: [[3.862, -0.401]], aggressive: false, speed: 0.679}
      - {start: [1.958, -9.889], goal: [-2.0, -1.23], via: [[2.959, -0.369], [3.744, -1.23]], aggressive: true, speed: 0.679}
  - name: test_000079_straight_mixed
    group: straight
    path: {type: straight, length: 14.155}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000079]
    walkers:
      - {start: [11.893, 4.024], goal: [10.511, -3.948], aggressive: false, speed: 0.861}
      - {start: [11.026, -4.921], goal: [12.557, 3.909], aggressive: false, speed: 0.997}
      - {start: [12.619, 5.667], goal: [10.939, -4.022], aggressive: false, speed: 0.72}
      - {start: [10.666, -6.628], goal: [12.494, 3.92], aggressive: false, speed: 0.737}
      - {start: [12.688, 7.424], goal: [10.71, -3.982], aggressive: true, speed: 0.986}
      - {start: [10.154, -8.308], goal: [12.28, 3.957], aggressive: true, speed: 0.828}
      - {start: [13.329, 9.082], goal: [11.054, -4.042], aggressive: false, speed: 0.944}
      - {start: [12.888, 0.221], goal: [-2.0, 0.221], aggressive: false, speed: 0.933}
      - {start: [8.403, -0.332], goal: [-2.0, -0.332], aggressive: true, speed: 0.962}
  - name: test_000080_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.78, 0.0], [6.334, -5.176]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000080]
    walkers:
      - {start: [8.462, -8.624], goal: [-2.0, 0.383], via: [[4.155, 0.106], [2.867, 0.383]], aggressive: false, speed: 0.758}
      - {start: [4.241, -0.052], goal: [-2.0, 0.391], via: [[3.161, 0.391]], aggressive: true, speed: 0.988}
  - name: test_000081_circle_crossing
    group: circle
    path: {type: circle, diameter: 8.398, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000081]
    walkers:
      - {start: [0.192, 3.73], goal: [7.896, 7.114], aggressive: false, speed: 0.943}
      - {start: [8.449, 8.074], goal: [-0.072, 4.332], aggressive: false, speed: 0.92}
      - {start: [-1.415, 2.95], goal: [7.924, 7.051], aggressive: false, speed: 0.705}
      - {start: [-2.364, 2.892], goal: [7.791, 7.353], aggressive: false, speed: 0.764}
      - {start: [-1.959, 4.284], goal: [1.676, 12.732], aggressive: true, speed: 0.773}
      - {start: [1.845, 13.58], goal: [-2.124, 4.355], aggressive: true, speed: 0.805}
      - {start: [-2.67, 1.66], goal: [2.029, 12.58], aggressive: true, speed: 0.803}
      - {start: [2.516, 15.132], goal: [-2.122, 4.354], aggressive: true, speed: 0.955}
  - name: test_000082_straight_standing
    group: straight
    path: {type: straight, length: 13.285}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000082]
    static_positions: [[2.246, -0.03], [11.404, -2.223], [9.369, -1.842], [10.214, -1.993], [4.943, -0.174], [4.486, 1.814]]
    start_offset: [0.141, -0.167]
  - name: test_000083_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.775, 0.0], [4.652, -3.12]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000083]
    start_offset: [-0.172, -0.307]
    walkers:
      - {start: [3.189, -0.479], goal: [5.518, -4.35], aggressive: true, speed: 0.528}
      - {start: [2.545, 0.232], goal: [5.624, -4.286], via: [[3.322, -0.458]], aggressive: false, speed: 0.669}
      - {start: [3.335, -1.446], goal: [5.197, -4.542], aggressive: false, speed: 0.444}
  - name: test_000084_circle_groups
    group: circle
    path: {type: circle, diameter: 8.869, clockwise: false}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000084]
    static_positions: [[-2.136, 9.11], [-3.258, 9.42], [-2.884, 8.297]]
  - name: test_000085_circle_mixed
    group: circle
    path: {type: circle, diameter: 7.159, clockwise: false}
    static: 0
    regular: 1
    aggressive: 2
    seeds: [30000000085]
    crowd_center: [2.728, 5.238]
    crowd_radius: 4.335
    start_offset: [0.392, 0.131]
    walkers:
      - {start: [-3.58, 4.657], goal: [-1.995, -0.216], via: [[-3.149, 5.594], [-2.479, 6.378], [-1.628, 6.946], [-0.646, 7.262], [0.385, 7.298], [1.387, 7.051], [2.282, 6.54], [3.004, 5.803], [3.498, 4.897], [3.725, 3.891], [3.668, 2.862], [3.332, 1.887], [2.743, 1.04], [1.945, 0.387], [0.998, -0.023], [-0.015, -0.16]], aggressive: true, speed: 0.915}
      - {start: [-4.485, 5.07], goal: [-1.967, -1.204], via: [[-3.909, 6.236], [-3.036, 7.202], [-1.933, 7.892], [-0.684, 8.256], [0.617, 8.265], [1.872, 7.92], [2.984, 7.245], [3.834, 6.345], [4.442, 5.195], [4.714, 3.922], [4.629, 2.624], [4.193, 1.398], [3.439, 0.337], [2.424, -0.478], [1.226, -0.985], [-0.001, -1.149]], aggressive: false, speed: 0.915}
  - name: test_000086_circle_mixed
    group: circle
    path: {type: circle, diameter: 8.79, clockwise: false}
    static: 3
    regular: 3
    aggressive: 0
    seeds: [30000000086]
    static_positions: [[-4.112, 5.487], [-3.197, -1.062], [1.573, 9.286]]
    crowd_center: [-3.445, 8.093]
    crowd_radius: 4.071
  - name: test_000087_circle_crowd
    group: circle
    path: {type: circle, diameter: 6.093, clockwise: false}
    static: 0
    regular: 4
    aggressive: 2
    seeds: [30000000087]
    crowd_center: [3.207, 4.174]
    crowd_radius: 3.791
    start_offset: [0.188, -0.195]
  - name: test_000088_straight_standing
    group: straight
    path: {type: straight, length: 13.195}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000088]
    static_positions: [[7.169, -0.221], [11.046, -0.028], [9.159, 2.279]]
    start_offset: [0.445, 0.223]
  - name: test_000089_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.832, 0.0], [2.195, 0.015], [2.556, 0.059], [2.913, 0.133], [3.262, 0.235], [3.601, 0.366], [3.929, 0.523], [4.243, 0.707], [4.541, 0.916], [4.821, 1.148], [5.081, 1.402], [5.32, 1.677], [6.779, 3.502], [7.034, 3.799], [7.309, 4.079], [7.602, 4.338], [7.913, 4.577], [8.24, 4.794], [8.58, 4.988], [8.933, 5.157], [9.297, 5.303], [9.671, 5.422], [10.051, 5.516], [10.437, 5.583], [10.827, 5.624], [11.219, 5.637], [13.316, 5.637]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000089]
    start_offset: [0.418, -0.362]
    walkers:
      - {start: [6.27, 2.684], goal: [-2.0, -0.114], via: [[5.09, 1.252], [4.366, 0.655], [3.527, 0.216], [2.625, -0.043]], aggressive: false, speed: 0.601}
      - {start: [7.609, 3.962], goal: [-2.0, -0.287], via: [[5.243, 1.16], [4.488, 0.528], [3.611, 0.062], [2.679, -0.208]], aggressive: true, speed: 0.967}
  - name: test_000090_straight_crossing
    group: straight
    path: {type: straight, length: 9.166}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000090]
    walkers:
      - {start: [1.37, 2.97], goal: [3.819, -3.129], aggressive: true, speed: 0.7}
      - {start: [0.955, 4.165], goal: [3.874, -3.107], aggressive: false, speed: 0.945}
      - {start: [0.431, 4.778], goal: [3.635, -3.203], aggressive: false, speed: 0.752}
      - {start: [4.567, -5.297], goal: [1.265, 2.928], aggressive: false, speed: 0.904}
      - {start: [-0.053, 5.691], goal: [3.534, -3.243], aggressive: false, speed: 0.713}
  - name: test_000091_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.252, 4.514], [3.433, 8.336], [-0.537, 8.822]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000091]
    static_positions: [[1.828, 1.553], [4.378, 3.072], [1.49, 2.625], [3.942, 4.113], [0.988, 3.853], [1.114, 5.863], [4.024, 5.609], [1.565, 6.987]]
    walkers:
      - {start: [1.296, 8.715], goal: [-1.5, -0.117], via: [[3.218, 8.48], [3.314, 7.556], [2.457, 4.781], [2.599, 3.941], [3.997, 0.33], [3.341, -0.117]], aggressive: false, speed: 0.958}
  - name: test_000092_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.818, 0.0], [3.274, -3.666], [-0.187, -7.468], [-3.327, -4.932]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000092]
    start_offset: [-0.004, -0.244]
    walkers:
      - {start: [-5.067, -3.28], goal: [-2.0, -0.192], via: [[-0.62, -6.871], [3.068, -3.607], [2.74, -0.93], [2.764, -0.192]], aggressive: false, speed: 0.661}
      - {start: [-4.64, -2.491], goal: [-2.0, -1.074], via: [[-0.157, -6.112], [-0.864, -6.617], [2.369, -3.066], [1.842, -1.074]], aggressive: false, speed: 0.661}
      - {start: [-4.028, -1.853], goal: [-2.0, -1.955], via: [[0.439, -5.461], [-1.482, -5.987], [1.739, -2.449], [1.23, -3.072], [0.994, -1.173], [2.785, -1.955]], aggressive: false, speed: 0.661}
  - name: test_000093_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.532, 0.0], [6.314, -3.923], [11.525, -2.282], [10.975, -7.374]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000093]
    walkers:
      - {start: [5.226, -0.171], goal: [-2.0, -0.171], aggressive: true, speed: 0.858}
      - {start: [5.173, -1.045], goal: [-2.0, -1.045], aggressive: false, speed: 0.858}
  - name: test_000094_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.18, 0.0], [4.556, 4.812]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000094]
    walkers:
      - {start: [5.126, 8.603], goal: [-2.0, -0.273], via: [[4.511, 0.727], [3.925, -0.273]], aggressive: false, speed: 0.73}
      - {start: [6.033, 8.436], goal: [-2.0, -1.19], via: [[5.421, 0.611], [3.887, -1.19]], aggressive: false, speed: 0.73}
      - {start: [6.953, 8.442], goal: [-2.0, -2.107], via: [[6.338, 0.575], [3.918, -2.107]], aggressive: true, speed: 0.73}
  - name: test_000095_straight_groups
    group: straight
    path: {type: straight, length: 5.265}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000095]
    static_positions: [[2.888, -1.53], [2.873, -2.673], [3.823, -2.257], [3.217, 0.528], [3.2, 1.715]]
    start_offset: [0.195, -0.401]
  - name: test_000096_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.676, 4.427]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000096]
    static_positions: [[4.794, 2.267], [5.599, 1.453]]
  - name: test_000097_straight_head_on_group
    group: straight
    path: {type: straight, length: 7.979}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000097]
    walkers:
      - {start: [11.404, -0.386], goal: [-2.0, -0.386], aggressive: false, speed: 0.744}
      - {start: [11.496, -1.342], goal: [-2.0, -1.342], aggressive: false, speed: 0.744}
      - {start: [11.54, -2.298], goal: [-2.0, -2.298], aggressive: false, speed: 0.744}
  - name: test_000098_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.483, 0.0], [8.002, 1.701]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000098]
    start_offset: [0.19, -0.019]
    walkers:
      - {start: [4.873, -0.033], goal: [9.439, 2.174], aggressive: false, speed: 0.467}
      - {start: [3.099, -0.15], goal: [9.418, 2.218], via: [[4.069, -0.15], [5.053, 0.108]], aggressive: true, speed: 0.354}
      - {start: [5.78, 0.562], goal: [9.378, 2.301], aggressive: false, speed: 0.647}
  - name: test_000099_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.248, 0.0], [2.643, 0.015], [3.036, 0.06], [3.424, 0.136], [3.805, 0.24], [4.177, 0.374], [4.538, 0.536], [4.885, 0.724], [5.217, 0.939], [5.532, 1.179], [5.827, 1.442], [6.101, 1.726], [6.353, 2.031], [6.581, 2.354], [6.783, 2.694], [6.959, 3.048], [7.107, 3.415], [7.226, 3.792], [7.691, 5.477], [7.813, 5.835], [7.976, 6.177], [8.179, 6.496], [8.418, 6.79], [8.69, 7.053], [8.991, 7.283], [9.317, 7.475], [9.664, 7.627], [10.026, 7.738], [10.399, 7.805], [10.777, 7.827], [13.421, 7.827]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000099]
    static_positions: [[4.34, 2.677], [9.201, 6.323]]
  - name: test_000100_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.634, 0.0], [2.998, 0.019], [3.359, 0.077], [3.711, 0.172], [4.052, 0.304], [4.376, 0.47], [4.682, 0.67], [4.964, 0.901], [5.221, 1.161], [5.449, 1.446], [6.885, 3.451], [7.129, 3.762], [7.399, 4.051], [7.693, 4.316], [8.009, 4.555], [8.344, 4.765], [8.695, 4.946], [9.062, 5.096], [9.439, 5.213], [9.826, 5.298], [10.218, 5.349], [10.613, 5.366], [12.408, 5.366]]}
    static: 15
    regular: 0
    aggressive: 0
    seeds: [30000000100]
    static_positions: [[3.858, 1.668], [5.954, 0.101], [6.936, 1.087], [5.037, 3.194], [7.622, 2.048], [5.682, 4.113], [8.24, 2.882], [6.553, 5.27], [8.812, 3.398], [7.987, 6.1], [9.571, 3.808], [9.333, 6.563], [10.376, 3.942], [10.788, 6.694], [11.259, 3.962]]
    start_offset: [0.382, -0.388]
  - name: test_000101_straight_along
    group: straight
    path: {type: straight, length: 11.619}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000101]
    start_offset: [0.007, 0.092]
    walkers:
      - {start: [6.865, -0.208], goal: [13.119, -0.208], aggressive: false, speed: 0.684}
      - {start: [3.351, -0.283], goal: [13.119, -0.283], aggressive: false, speed: 0.335}
  - name: test_000102_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.541, 0.0], [2.924, -0.013], [3.304, -0.051], [3.682, -0.115], [4.054, -0.204], [4.419, -0.318], [4.776, -0.456], [5.123, -0.618], [5.458, -0.803], [5.78, -1.01], [6.088, -1.238], [6.379, -1.486], [6.654, -1.753], [6.909, -2.038], [7.145, -2.339], [7.36, -2.655], [8.741, -4.84], [8.951, -5.13], [9.195, -5.39], [9.47, -5.618], [9.771, -5.81], [10.094, -5.962], [10.433, -6.073], [10.784, -6.14], [11.141, -6.162], [12.741, -6.162]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000102]
    crowd_center: [8.173, -4.746]
    crowd_radius: 4.464
    start_offset: [-0.129, 0.176]
  - name: test_000103_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.663, 0.0], [7.95, 3.929], [12.838, 2.433], [10.069, -0.455]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000103]
    static_positions: [[3.478, 1.667], [6.383, 2.134], [12.866, -1.114], [5.681, 5.023]]
    walkers:
      - {start: [5.138, 0.957], goal: [-2.0, 0.25], via: [[4.56, 0.276]], aggressive: true, speed: 0.922}
  - name: test_000104_circle_crossing
    group: circle
    path: {type: circle, diameter: 4.782, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000104]
    walkers:
      - {start: [-2.431, 1.728], goal: [5.164, 6.713], aggressive: false, speed: 0.776}
      - {start: [5.919, 7.485], goal: [-2.558, 1.922], aggressive: false, speed: 0.834}
      - {start: [-4.244, 0.647], goal: [5.114, 6.79], aggressive: true, speed: 0.915}
  - name: test_000105_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.889, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000105]
    static_positions: [[0.467, -2.659], [1.256, -3.401]]
    walkers:
      - {start: [2.489, -2.999], goal: [-1.994, 0.187], via: [[2.519, -2.059], [2.205, -1.164], [1.59, -0.453], [0.752, -0.009]], aggressive: false, speed: 0.694}
      - {start: [0.483, -5.097], goal: [-1.988, 0.335], via: [[1.434, -4.728], [2.169, -4.049], [2.608, -3.128], [2.676, -2.11], [2.371, -1.158], [1.722, -0.37], [0.829, 0.122]], aggressive: false, speed: 0.823}
      - {start: [0.691, -6.039], goal: [-1.949, 1.297], via: [[1.994, -5.512], [3.003, -4.535], [3.547, -3.345], [3.624, -1.942], [3.169, -0.613], [2.322, 0.383], [1.085, 1.05], [-0.114, 1.222]], aggressive: false, speed: 0.823}
  - name: test_000106_straight_groups
    group: straight
    path: {type: straight, length: 9.875}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000106]
    static_positions: [[7.736, 1.818], [7.387, 2.805], [6.25, 2.578], [6.729, 1.523]]
    start_offset: [-0.297, 0.22]
  - name: test_000107_straight_crowd
    group: straight
    path: {type: straight, length: 9.614}
    static: 0
    regular: 1
    aggressive: 2
    seeds: [30000000107]
    crowd_center: [4.249, -0.374]
    crowd_radius: 4.706
    start_offset: [0.003, 0.433]
  - name: test_000108_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.978, 0.0], [4.239, -4.429], [5.686, -7.741], [3.137, -9.197]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000108]
    start_offset: [-0.083, -0.395]
    walkers:
      - {start: [0.498, -10.428], goal: [-2.0, -0.24], via: [[4.801, -7.97], [5.413, -7.715], [4.223, -4.991], [3.971, -3.96], [3.796, -0.992], [3.917, -0.256]], aggressive: true, speed: 0.754}
      - {start: [-0.112, -9.75], goal: [-2.0, -1.131], via: [[4.854, -6.913], [4.383, -7.585], [3.23, -4.937], [2.891, -0.779], [3.719, -1.131]], aggressive: false, speed: 0.754}
      - {start: [-0.279, -8.819], goal: [-2.0, -2.023], via: [[3.998, -6.376], [3.745, -8.35], [2.562, -5.642], [2.188, -4.003], [2.014, -1.053], [3.663, -2.021]], aggressive: false, speed: 0.754}
  - name: test_000109_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.768, 0.0], [7.847, 1.681], [12.455, 1.633]]}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000109]
    crowd_center: [5.331, -0.248]
    crowd_radius: 4.835
  - name: test_000110_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.383, 0.0], [3.384, 5.276]]}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000110]
    crowd_center: [3.481, 0.874]
    crowd_radius: 4.113
    start_offset: [0.18, 0.032]
  - name: test_000111_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.018, 0.0], [1.402, 0.014], [1.785, 0.056], [2.163, 0.125], [2.536, 0.222], [2.9, 0.346], [3.255, 0.496], [3.597, 0.671], [3.926, 0.871], [4.24, 1.094], [4.536, 1.339], [4.814, 1.605], [5.072, 1.891], [5.308, 2.195], [5.522, 2.515], [5.712, 2.849], [6.299, 3.977], [6.494, 4.316], [6.716, 4.637], [6.965, 4.939], [7.238, 5.219], [7.534, 5.475], [7.85, 5.705], [8.184, 5.908], [8.534, 6.082], [8.898, 6.226], [9.272, 6.339], [9.655, 6.421], [10.043, 6.47], [10.433, 6.486], [12.048, 6.486]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000111]
    static_positions: [[10.736, 8.211], [8.004, 5.68], [4.88, 1.748], [8.694, 4.514], [5.699, 2.991]]
    start_offset: [-0.046, -0.416]
  - name: test_000112_circle_groups
    group: circle
    path: {type: circle, diameter: 5.416, clockwise: true}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000112]
    static_positions: [[-2.155, -6.752], [-1.141, -7.25], [-0.698, -6.28], [-1.585, -5.744], [-4.44, -1.908], [-4.237, -0.915], [-5.19, -0.677], [-5.468, -1.714]]
  - name: test_000113_straight_standing
    group: straight
    path: {type: straight, length: 8.795}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000113]
    static_positions: [[2.744, -2.3], [5.286, 2.315], [4.763, 0.021], [6.71, 1.896]]
  - name: test_000114_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.217, 3.581], [-0.759, 6.187], [-5.371, 3.395]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000114]
    static_positions: [[1.937, 3.893]]
    start_offset: [0.328, 0.11]
    walkers:
      - {start: [-5.947, 4.399], goal: [-2.0, -1.158], via: [[-1.821, 6.897], [0.342, 6.761], [2.519, 4.855], [3.411, 3.781], [4.701, 1.19], [3.788, -1.158]], aggressive: true, speed: 0.879}
      - {start: [-6.322, 5.34], goal: [-2.0, -2.156], via: [[-2.231, 7.817], [1.088, 7.436], [3.246, 5.546], [4.342, 4.151], [5.621, 1.583], [3.738, -2.156]], aggressive: false, speed: 0.879}
  - name: test_000115_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.706, 0.0], [8.076, -1.993]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000115]
    start_offset: [0.479, -0.25]
    walkers:
      - {start: [10.93, -2.796], goal: [-2.0, 0.241], via: [[2.818, 0.207]], aggressive: true, speed: 0.683}
      - {start: [8.949, -2.492], goal: [-2.0, -0.164], via: [[2.73, -0.188]], aggressive: false, speed: 0.609}
      - {start: [6.936, -1.816], goal: [-2.0, -0.231], via: [[2.611, -0.236]], aggressive: false, speed: 0.724}
  - name: test_000116_circle_groups
    group: circle
    path: {type: circle, diameter: 7.473, clockwise: false}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000116]
    static_positions: [[-3.907, 0.308], [-4.901, 0.073], [-4.003, -0.737], [-0.535, 2.814], [-0.998, 1.682]]
  - name: test_000117_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.353, 0.0], [2.715, 0.016], [3.074, 0.066], [3.427, 0.148], [3.771, 0.261], [4.103, 0.406], [4.421, 0.58], [4.721, 0.782], [5.002, 1.011], [5.261, 1.264], [5.544, 1.546], [5.848, 1.805], [6.169, 2.042], [6.508, 2.254], [6.861, 2.44], [7.227, 2.599], [7.604, 2.73], [7.99, 2.833], [8.383, 2.907], [8.779, 2.952], [9.178, 2.967], [10.929, 2.967]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000117]
    static_positions: [[8.058, 0.737], [7.105, 1.069], [7.21, -0.027]]
  - name: test_000118_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.094, 0.0], [7.209, 3.395], [3.278, 4.135], [-0.434, 7.096]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000118]
    static_positions: [[4.338, 2.464], [4.429, 3.878], [5.9, 5.972], [2.574, 4.862]]
    start_offset: [0.34, 0.318]
  - name: test_000119_circle_corridor
    group: circle
    path: {type: circle, diameter: 7.765, clockwise: false}
    static: 11
    regular: 0
    aggressive: 0
    seeds: [30000000119]
    static_positions: [[1.533, 2.12], [3.956, 0.285], [4.713, 1.2], [2.262, 2.955], [5.108, 2.437], [5.407, 3.652], [2.391, 4.092], [5.266, 4.898], [4.979, 5.994], [2.132, 5.135], [4.246, 6.978]]
  - name: test_000120_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.885, -5.123], [3.389, -9.97], [6.712, -7.744]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000120]
    static_positions: [[2.438, -3.851], [2.577, 1.601], [4.609, -2.468], [1.542, -1.737], [3.313, -4.908], [4.386, -4.858], [4.339, -3.563], [3.298, -3.64]]
    start_offset: [0.201, 0.092]
  - name: test_000121_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.598, 0.0], [9.537, -3.031], [6.042, -4.976], [8.806, -7.885]]}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000121]
    crowd_center: [8.85, -3.046]
    crowd_radius: 4.484
  - name: test_000122_circle_crossing
    group: circle
    path: {type: circle, diameter: 9.011, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000122]
    start_offset: [0.114, 0.497]
    walkers:
      - {start: [-5.765, -11.717], goal: [-0.716, -3.714], aggressive: false, speed: 0.796}
      - {start: [-0.259, -3.291], goal: [-5.628, -11.803], aggressive: false, speed: 0.924}
      - {start: [-5.904, -13.053], goal: [-0.213, -4.032], aggressive: true, speed: 0.905}
      - {start: [0.651, -2.442], goal: [-5.361, -11.972], aggressive: true, speed: 0.72}
      - {start: [-6.807, -13.906], goal: [-0.474, -3.867], aggressive: false, speed: 0.994}
      - {start: [-7.017, -15.076], goal: [-0.096, -4.105], aggressive: true, speed: 0.796}
      - {start: [-7.733, -15.928], goal: [-0.224, -4.025], aggressive: false, speed: 0.711}
  - name: test_000123_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.093, 0.0], [1.48, 0.014], [1.864, 0.054], [2.245, 0.122], [2.62, 0.216], [2.987, 0.336], [3.346, 0.481], [3.693, 0.651], [4.027, 0.845], [4.347, 1.062], [4.651, 1.301], [4.937, 1.561], [5.205, 1.84], [5.452, 2.137], [5.678, 2.451], [5.882, 2.78], [6.061, 3.122], [6.217, 3.476], [6.347, 3.84], [6.451, 4.213], [6.529, 4.591], [6.72, 5.714], [6.796, 6.086], [6.899, 6.452], [7.027, 6.81], [7.18, 7.158], [7.357, 7.495], [7.556, 7.818], [7.779, 8.126], [8.022, 8.419], [8.285, 8.693], [8.566, 8.948], [8.865, 9.183], [9.18, 9.397], [9.508, 9.587], [9.85, 9.755], [10.202, 9.898], [10.563, 10.016], [10.932, 10.108], [11.306, 10.174], [11.684, 10.214], [12.064, 10.228], [14.626, 10.228]]}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [30000000123]
    crowd_center: [8.122, 9.353]
    crowd_radius: 4.548
    walkers:
      - {start: [5.689, 1.812], goal: [-2.0, -0.391], via: [[5.032, 1.12], [4.282, 0.546], [3.424, 0.091], [2.53, -0.209], [1.589, -0.366]], aggressive: false, speed: 0.66}
      - {start: [6.314, 1.128], goal: [-2.0, -1.308], via: [[5.433, 0.253], [4.455, -0.42], [3.306, -0.936], [2.142, -1.224]], aggressive: false, speed: 0.66}
      - {start: [7.138, 0.684], goal: [-2.0, -2.226], via: [[6.272, -0.234], [5.317, -0.97], [4.116, -1.609], [2.981, -1.989], [1.732, -2.196]], aggressive: false, speed: 0.66}
      - {start: [3.458, 5.99], goal: [10.409, 6.849], aggressive: false, speed: 0.702}
      - {start: [2.487, 6.199], goal: [10.369, 7.174], aggressive: false, speed: 0.847}
      - {start: [3.741, 9.734], goal: [10.944, 5.211], aggressive: false, speed: 0.797}
      - {start: [11.425, 4.525], goal: [3.568, 9.459], aggressive: false, speed: 0.816}
      - {start: [2.561, 10.759], goal: [11.071, 5.414], aggressive: false, speed: 0.937}
  - name: test_000124_straight_head_on_group
    group: straight
    path: {type: straight, length: 14.078}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000124]
    start_offset: [-0.121, -0.146]
    walkers:
      - {start: [11.375, -0.165], goal: [-2.0, -0.165], aggressive: true, speed: 0.905}
      - {start: [11.512, -1.032], goal: [-2.0, -1.032], aggressive: false, speed: 0.905}
  - name: test_000125_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.869, 0.0], [3.252, -0.013], [3.633, -0.053], [4.01, -0.12], [4.382, -0.212], [4.747, -0.33], [5.102, -0.473], [5.447, -0.64], [5.779, -0.831], [6.098, -1.045], [6.4, -1.28], [6.686, -1.536], [6.953, -1.81], [7.2, -2.103], [7.427, -2.412], [7.631, -2.737], [7.812, -3.074], [7.97, -3.424], [8.103, -3.783], [8.653, -5.448], [8.792, -5.801], [8.97, -6.135], [9.185, -6.447], [9.435, -6.733], [9.715, -6.989], [10.022, -7.211], [10.352, -7.396], [10.702, -7.543], [11.065, -7.65], [11.439, -7.714], [11.817, -7.736], [14.44, -7.736]]}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000125]
    static_positions: [[6.349, 0.519], [5.149, -2.275], [7.314, -0.101], [8.03, -0.859], [6.066, -2.915], [8.544, -1.462], [9.181, -2.318], [6.634, -4.028], [9.525, -3.268], [9.752, -4.122], [7.086, -5.317], [10.008, -4.922]]
    start_offset: [-0.119, 0.201]
  - name: test_000126_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.159, 0.0], [2.547, 0.016], [2.932, 0.062], [3.312, 0.139], [3.685, 0.247], [4.048, 0.384], [4.399, 0.55], [4.736, 0.743], [5.056, 0.963], [5.357, 1.207], [5.638, 1.475], [5.896, 1.765], [6.143, 2.044], [6.407, 2.307], [6.69, 2.551], [6.988, 2.775], [7.3, 2.978], [7.626, 3.16], [7.963, 3.319], [8.31, 3.455], [8.665, 3.567], [9.028, 3.655], [9.395, 3.718], [9.766, 3.756], [10.139, 3.768], [12.621, 3.768]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000126]
    start_offset: [0.473, -0.427]
    walkers:
      - {start: [3.597, 0.11], goal: [14.121, 3.661], via: [[4.513, 0.493], [5.333, 1.05], [6.708, 2.423], [7.491, 2.962], [8.355, 3.356], [9.282, 3.59]], aggressive: false, speed: 0.551}
      - {start: [5.038, 1.264], goal: [14.121, 4.013], via: [[6.424, 2.645], [7.255, 3.233], [8.18, 3.667], [9.176, 3.929]], aggressive: false, speed: 0.302}
      - {start: [4.38, 2.105], goal: [-2.0, 1.313], via: [[3.818, 1.732], [3.207, 1.475], [2.504, 1.333]], aggressive: false, speed: 0.876}
      - {start: [3.73, 2.828], goal: [-2.0, 2.284], via: [[2.901, 2.397]], aggressive: false, speed: 0.876}
      - {start: [0.828, 4.013], goal: [4.55, -3.873], aggressive: false, speed: 0.769}
      - {start: [0.123, 4.722], goal: [4.247, -4.016], aggressive: true, speed: 0.945}
      - {start: [2.683, 3.175], goal: [8.811, -0.159], aggressive: false, speed: 0.705}
      - {start: [9.623, -0.26], goal: [2.826, 3.438], aggressive: true, speed: 0.996}
  - name: test_000127_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.119, 0.0], [1.513, -0.023], [1.903, -0.093], [2.281, -0.209], [2.643, -0.368], [2.983, -0.569], [3.297, -0.809], [3.581, -1.085], [3.83, -1.392], [4.041, -1.726], [4.211, -2.083], [5.295, -4.755], [5.457, -5.11], [5.649, -5.451], [5.869, -5.775], [6.115, -6.078], [6.386, -6.36], [6.68, -6.618], [6.995, -6.85], [7.328, -7.054], [7.678, -7.23], [8.041, -7.375], [8.415, -7.489], [8.797, -7.572], [9.185, -7.621], [9.576, -7.638], [11.42, -7.638]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000127]
    walkers:
      - {start: [4.694, -3.036], goal: [-2.0, 0.089], via: [[3.926, -1.382], [3.302, -0.702], [2.514, -0.213], [1.629, 0.047]], aggressive: false, speed: 0.959}
      - {start: [13.627, -7.577], goal: [-2.0, 0.061], via: [[9.732, -7.577], [8.771, -7.503], [7.852, -7.234], [7.007, -6.779], [6.277, -6.158], [5.693, -5.399], [4.158, -1.828], [3.594, -1.017], [2.82, -0.402], [1.902, -0.036]], aggressive: false, speed: 0.992}
  - name: test_000128_straight_crossing
    group: straight
    path: {type: straight, length: 6.135}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000128]
    start_offset: [0.361, 0.205]
    walkers:
      - {start: [4.39, 4.825], goal: [1.054, -4.568], aggressive: true, speed: 0.92}
      - {start: [5.022, 5.379], goal: [1.441, -4.705], aggressive: false, speed: 0.739}
  - name: test_000129_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.643, 0.0], [6.919, 3.346], [12.452, 4.121]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000129]
    static_positions: [[3.695, -1.735], [8.601, 1.514], [3.862, 0.833], [7.96, 5.444], [2.031, 1.79]]
    start_offset: [-0.185, -0.243]
  - name: test_000130_circle_groups
    group: circle
    path: {type: circle, diameter: 6.478, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000130]
    static_positions: [[-0.943, -6.526], [-1.469, -7.614]]
    start_offset: [-0.188, -0.247]
  - name: test_000131_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.103, 0.0], [1.485, -0.021], [1.863, -0.085], [2.232, -0.19], [2.587, -0.336], [2.923, -0.52], [3.237, -0.74], [3.524, -0.994], [3.781, -1.279], [4.005, -1.59], [4.194, -1.924], [4.344, -2.276], [4.453, -2.644], [4.522, -3.021], [4.548, -3.403], [4.578, -5.918], [4.599, -6.307], [4.651, -6.693], [4.735, -7.073], [4.85, -7.445], [4.995, -7.807], [5.169, -8.155], [5.371, -8.488], [5.6, -8.803], [5.853, -9.099], [6.13, -9.373], [6.429, -9.623], [6.747, -9.847], [7.082, -10.045], [7.432, -10.215], [7.796, -10.356], [8.169, -10.466], [8.55, -10.545], [8.937, -10.593], [9.326, -10.609], [10.597, -10.609]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000131]
    start_offset: [-0.24, 0.242]
    walkers:
      - {start: [4.877, -6.806], goal: [-2.0, 0.197], via: [[4.691, -2.85], [4.372, -1.851], [3.787, -0.992], [2.972, -0.323], [2.01, 0.076], [0.98, 0.197]], aggressive: false, speed: 0.662}
      - {start: [5.811, -6.67], goal: [-2.0, 1.137], via: [[5.672, -3.175], [5.43, -1.95], [4.894, -0.882], [4.095, 0.019], [3.097, 0.676], [1.882, 1.065]], aggressive: false, speed: 0.662}
      - {start: [6.722, -6.436], goal: [-2.0, 2.077], via: [[6.545, -2.536], [6.051, -1.003], [5.196, 0.253], [3.889, 1.32], [2.468, 1.9], [0.989, 2.077]], aggressive: false, speed: 0.662}
  - name: test_000132_straight_groups
    group: straight
    path: {type: straight, length: 10.738}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000132]
    static_positions: [[3.41, -0.665], [4.018, -1.636]]
  - name: test_000133_circle_corridor
    group: circle
    path: {type: circle, diameter: 9.851, clockwise: false}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000133]
    static_positions: [[-2.055, 7.816], [-4.239, 9.516], [-5.045, 8.628], [-3.121, 6.78], [-5.746, 7.508], [-3.288, 6.033], [-6.058, 6.332]]
    start_offset: [0.106, 0.27]
  - name: test_000134_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.836, 0.0], [4.34, -3.71], [6.613, -6.979]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000134]
    static_positions: [[3.477, -6.757], [4.515, -7.207], [4.24, -6.025], [2.443, 1.381], [5.714, -5.903]]
  - name: test_000135_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.306, 0.0], [2.692, 0.016], [3.075, 0.064], [3.453, 0.144], [3.823, 0.255], [4.182, 0.397], [4.529, 0.567], [4.86, 0.767], [5.173, 0.993], [5.467, 1.244], [5.738, 1.519], [5.986, 1.815], [6.208, 2.131], [6.403, 2.464], [6.57, 2.813], [6.707, 3.174], [6.813, 3.545], [6.889, 3.924], [6.932, 4.308], [6.943, 4.694], [6.955, 5.077], [6.998, 5.457], [7.072, 5.832], [7.178, 6.2], [7.314, 6.557], [7.479, 6.902], [7.672, 7.232], [7.892, 7.545], [8.137, 7.839], [8.406, 8.111], [8.697, 8.36], [9.007, 8.584], [9.335, 8.781], [9.678, 8.95], [10.034, 9.09], [10.4, 9.2], [10.774, 9.279], [11.154, 9.327], [11.536, 9.343], [13.454, 9.343]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000135]
    static_positions: [[9.453, 5.976]]
    start_offset: [-0.194, -0.225]
    walkers:
      - {start: [7.005, 3.046], goal: [-2.0, -0.327], via: [[6.599, 2.152], [6.035, 1.364], [5.307, 0.687], [4.481, 0.179], [3.566, -0.161], [2.591, -0.316]], aggressive: true, speed: 0.903}
      - {start: [7.355, 5.126], goal: [-2.0, -0.391], via: [[7.312, 4.191], [7.125, 3.213], [6.74, 2.273], [6.178, 1.436], [5.472, 0.734], [4.612, 0.172], [3.677, -0.197], [2.693, -0.372]], aggressive: true, speed: 0.927}
      - {start: [5.044, 1.021], goal: [-2.0, 0.098], via: [[4.282, 0.555], [3.442, 0.246], [2.563, 0.109]], aggressive: false, speed: 0.905}
  - name: test_000136_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.265, 0.0], [2.271, -3.467], [-1.868, -5.031]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000136]
    walkers:
      - {start: [-3.061, -5.345], goal: [-2.0, -0.128], via: [[1.565, -3.597], [2.306, -3.149], [3.785, -0.578]], aggressive: true, speed: 0.732}
      - {start: [-5.349, -6.086], goal: [-2.0, -0.244], via: [[1.829, -3.373], [2.353, -2.834], [3.788, -0.34]], aggressive: true, speed: 0.855}
  - name: test_000137_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.724, 0.0], [4.519, -4.402], [0.418, -3.823], [1.447, -7.688]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000137]
    static_positions: [[3.686, 1.674], [5.068, -2.04], [-0.2, -6.266], [2.527, -1.417], [3.508, -0.869]]
  - name: test_000138_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.993, 0.0], [7.233, 4.325]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000138]
    static_positions: [[2.458, 1.469], [3.14, -1.41], [3.781, 1.47], [4.405, -1.412], [5.013, 1.987], [8.065, 1.869]]
    start_offset: [-0.064, 0.118]
  - name: test_000139_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.047, 0.0], [3.831, -3.994], [7.823, -4.245], [7.786, -0.152]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000139]
    start_offset: [-0.431, 0.359]
  - name: test_000140_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.316, 0.0], [3.827, -5.956], [5.918, -7.638]]}
    static: 5
    regular: 2
    aggressive: 1
    seeds: [30000000140]
    static_positions: [[1.952, -1.76], [5.018, -2.079], [2.087, -3.059], [5.013, -3.407], [2.265, -4.283]]
    crowd_center: [2.858, -0.798]
    crowd_radius: 3.719
    start_offset: [0.081, 0.27]
    walkers:
      - {start: [3.596, -1.471], goal: [7.183, -8.459], via: [[3.925, -5.304], [4.185, -6.047]], aggressive: true, speed: 0.405}
      - {start: [3.562, -0.539], goal: [7.212, -8.423], via: [[3.972, -5.315], [4.223, -6.019]], aggressive: false, speed: 0.48}
      - {start: [2.893, 0.215], goal: [7.221, -8.411], via: [[3.58, -0.564], [3.989, -5.327], [4.241, -6.014]], aggressive: false, speed: 0.568}
  - name: test_000141_circle_crowd
    group: circle
    path: {type: circle, diameter: 8.011, clockwise: false}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000141]
    crowd_center: [1.746, 8.514]
    crowd_radius: 4.339
  - name: test_000142_straight_corridor
    group: straight
    path: {type: straight, length: 12.383}
    static: 17
    regular: 0
    aggressive: 0
    seeds: [30000000142]
    static_positions: [[1.748, 1.274], [2.061, -1.33], [2.516, 1.318], [3.002, -1.402], [3.349, 1.375], [3.805, -1.435], [4.24, 1.451], [4.672, -1.418], [5.068, 1.504], [5.845, 1.386], [6.252, -1.284], [6.661, 1.33], [7.058, -1.399], [7.538, 1.391], [7.847, -1.393], [8.311, 1.356], [8.743, -1.434]]
  - name: test_000143_straight_crowd
    group: straight
    path: {type: straight, length: 13.913}
    static: 0
    regular: 4
    aggressive: 0
    seeds: [30000000143]
    crowd_center: [5.407, -0.159]
    crowd_radius: 4.126
    start_offset: [0.46, -0.38]
  - name: test_000144_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.195, -4.887]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000144]
    static_positions: [[4.764, -3.643], [2.702, -2.158], [2.124, -3.076], [5.39, -1.98], [1.296, -2.564], [0.452, -2.223], [1.126, 1.591], [2.31, 1.469]]
  - name: test_000145_circle_head_on
    group: circle
    path: {type: circle, diameter: 7.12, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000145]
    start_offset: [0.382, -0.441]
    walkers:
      - {start: [-3.925, -3.387], goal: [-1.989, 0.425], via: [[-3.82, -4.479], [-3.417, -5.499], [-2.748, -6.368], [-1.865, -7.018], [-0.836, -7.399], [0.257, -7.48], [1.331, -7.257], [2.301, -6.745], [3.091, -5.985], [3.641, -5.036], [3.907, -3.972], [3.869, -2.876], [3.529, -1.833], [2.915, -0.925], [2.073, -0.222], [1.07, 0.221], [0.004, 0.369]], aggressive: false, speed: 0.681}
      - {start: [1.071, -6.689], goal: [-2.006, -0.196], via: [[1.834, -6.312], [2.476, -5.753], [2.96, -5.036], [3.238, -4.232], [3.303, -3.369], [3.143, -2.533], [2.778, -1.765], [2.217, -1.106], [1.517, -0.622], [0.717, -0.331]], aggressive: false, speed: 0.943}
  - name: test_000146_straight_empty
    group: straight
    path: {type: straight, length: 12.459}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000146]
  - name: test_000147_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.753, 0.0], [9.891, 2.342], [9.471, 7.537], [5.484, 7.207]]}
    static: 18
    regular: 0
    aggressive: 0
    seeds: [30000000147]
    static_positions: [[1.2, 1.53], [1.603, -1.538], [2.01, 1.46], [2.405, -1.501], [2.898, 1.444], [3.281, -1.54], [3.71, 1.545], [4.069, -1.438], [4.537, 1.47], [5.58, -1.284], [6.339, -0.84], [5.434, 2.045], [7.092, -0.607], [6.203, 2.271], [7.765, -0.174], [6.9, 2.657], [8.553, -0.014], [7.645, 2.973]]
    start_offset: [0.44, -0.06]
    walkers:
      - {start: [9.906, 3.6], goal: [-1.5, -0.116], via: [[9.981, 2.664], [9.37, 1.977], [5.097, 0.029], [4.135, -0.116]], aggressive: false, speed: 0.725}
  - name: test_000148_circle_crowd
    group: circle
    path: {type: circle, diameter: 8.849, clockwise: false}
    static: 0
    regular: 2
    aggressive: 4
    seeds: [30000000148]
    crowd_center: [3.092, 7.477]
    crowd_radius: 3.752
  - name: test_000149_circle_crowd
    group: circle
    path: {type: circle, diameter: 5.474, clockwise: false}
    static: 0
    regular: 2
    aggressive: 2
    seeds: [30000000149]
    crowd_center: [1.072, 5.136]
    crowd_radius: 4.109
    start_offset: [-0.377, 0.48]
  - name: test_000150_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.493, 0.0], [2.89, 0.026], [3.281, 0.105], [3.658, 0.234], [4.015, 0.412], [4.346, 0.635], [4.644, 0.899], [4.905, 1.201], [5.123, 1.534], [5.296, 1.893], [5.42, 2.272], [5.494, 2.664], [5.637, 3.865], [5.702, 4.251], [5.804, 4.629], [5.943, 4.995], [6.116, 5.346], [6.322, 5.679], [6.559, 5.991], [6.825, 6.278], [7.118, 6.538], [7.435, 6.768], [7.772, 6.967], [8.127, 7.132], [8.496, 7.262], [8.876, 7.356], [9.264, 7.412], [9.655, 7.431], [11.276, 7.431]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000150]
    static_positions: [[3.498, 1.965], [6.09, 0.308], [6.639, 1.395], [3.937, 2.786], [7.077, 2.813], [4.106, 3.589], [7.141, 3.725]]
  - name: test_000151_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.668, 0.0], [9.7, 2.168], [12.041, -1.058]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000151]
    static_positions: [[5.198, 1.059], [6.675, 0.604], [11.817, 1.486], [2.295, -0.077], [4.028, 1.892], [3.413, -2.043]]
    start_offset: [0.336, -0.45]
  - name: test_000152_circle_mixed
    group: circle
    path: {type: circle, diameter: 7.522, clockwise: false}
    static: 1
    regular: 3
    aggressive: 2
    seeds: [30000000152]
    static_positions: [[-1.63, 7.015]]
    crowd_center: [2.804, 6.272]
    crowd_radius: 3.71
    start_offset: [0.217, 0.275]
  - name: test_000153_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.616, 0.0], [3.001, 0.016], [3.383, 0.065], [3.759, 0.145], [4.128, 0.257], [4.485, 0.4], [4.83, 0.572], [5.158, 0.773], [5.469, 1.0], [5.759, 1.253], [6.027, 1.529], [6.271, 1.827], [6.489, 2.145], [6.679, 2.479], [6.84, 2.829], [6.972, 3.191], [7.072, 3.562], [7.141, 3.941], [7.515, 6.642], [7.586, 7.033], [7.69, 7.417], [7.826, 7.791], [7.992, 8.152], [8.189, 8.497], [8.414, 8.825], [8.665, 9.133], [8.942, 9.418], [9.242, 9.679], [9.563, 9.914], [9.902, 10.121], [10.257, 10.299], [10.627, 10.446], [11.007, 10.562], [11.396, 10.645], [11.79, 10.695], [12.187, 10.712], [13.718, 10.712]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000153]
    static_positions: [[5.749, 1.48], [8.261, 8.627], [3.745, 1.478], [7.256, 9.132], [5.533, 5.339], [9.109, 6.016]]
  - name: test_000154_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.83, 0.0], [5.959, 2.532]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000154]
    walkers:
      - {start: [3.905, 0.142], goal: [6.9, 3.701], aggressive: true, speed: 0.419}
      - {start: [4.324, 0.977], goal: [6.732, 3.841], aggressive: false, speed: 0.304}
  - name: test_000155_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.547, 0.0], [8.314, 2.374]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000155]
    static_positions: [[1.491, 1.528], [1.937, -1.57], [2.435, 1.557], [3.047, -1.548], [3.31, 1.646], [4.571, -1.169]]
  - name: test_000156_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.344, 0.0], [2.737, 0.013], [3.129, 0.054], [3.518, 0.12], [3.901, 0.213], [4.277, 0.332], [4.643, 0.476], [4.999, 0.645], [5.343, 0.837], [5.673, 1.053], [5.988, 1.29], [6.285, 1.548], [6.565, 1.826], [6.825, 2.122], [7.064, 2.436], [7.281, 2.764], [7.476, 3.107], [7.646, 3.462], [7.792, 3.828], [7.913, 4.203], [8.008, 4.586], [8.077, 4.974], [8.12, 5.366], [8.135, 5.759], [8.124, 6.153], [8.086, 6.546], [7.823, 8.548], [7.792, 8.938], [7.799, 9.33], [7.846, 9.719], [7.932, 10.102], [8.055, 10.474], [8.215, 10.832], [8.409, 11.172], [8.637, 11.491], [8.896, 11.786], [9.182, 12.053], [9.494, 12.291], [9.828, 12.496], [10.181, 12.666], [10.549, 12.801], [10.929, 12.898], [11.317, 12.956], [11.708, 12.976], [13.031, 12.976]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000156]
    static_positions: [[10.046, 9.333], [4.885, 3.032], [5.404, 1.892]]
    start_offset: [0.205, 0.1]
  - name: test_000157_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.671, -3.986]]}
    static: 2
    regular: 2
    aggressive: 0
    seeds: [30000000157]
    static_positions: [[6.214, -1.183], [5.373, -1.885]]
    crowd_center: [3.494, -1.282]
    crowd_radius: 4.966
    walkers:
      - {start: [3.654, -1.94], goal: [3.363, -5.466], aggressive: false, speed: 0.669}
      - {start: [3.97, -0.236], goal: [3.312, -5.461], via: [[3.691, -0.869]], aggressive: false, speed: 0.318}
      - {start: [2.896, -0.16], goal: [3.389, -5.468], via: [[3.839, -0.16]], aggressive: false, speed: 0.556}
  - name: test_000158_straight_head_on_group
    group: straight
    path: {type: straight, length: 13.211}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000158]
    walkers:
      - {start: [12.461, 0.282], goal: [-2.0, 0.282], aggressive: false, speed: 0.898}
      - {start: [12.256, 1.212], goal: [-2.0, 1.212], aggressive: false, speed: 0.898}
      - {start: [12.56, 2.142], goal: [-2.0, 2.142], aggressive: true, speed: 0.898}
  - name: test_000159_straight_mixed
    group: straight
    path: {type: straight, length: 8.125}
    static: 4
    regular: 3
    aggressive: 1
    seeds: [30000000159]
    static_positions: [[3.235, 0.987], [4.383, 1.178], [5.089, -2.467], [5.801, -1.505]]
    crowd_center: [4.995, -0.713]
    crowd_radius: 3.89
    start_offset: [-0.133, -0.437]
    walkers:
      - {start: [9.905, 0.083], goal: [-2.0, 0.083], aggressive: false, speed: 0.88}
      - {start: [7.436, -0.388], goal: [-2.0, -0.388], aggressive: false, speed: 0.762}
      - {start: [5.977, -0.371], goal: [-2.0, -0.371], aggressive: false, speed: 0.933}
  - name: test_000160_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.187, 0.0], [6.368, -1.453]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000160]
    start_offset: [0.233, 0.281]
    walkers:
      - {start: [4.898, 3.561], goal: [1.366, -3.504], aggressive: false, speed: 0.92}
      - {start: [0.666, -3.871], goal: [4.485, 3.767], aggressive: false, speed: 0.804}
      - {start: [7.115, 2.028], goal: [2.153, -3.028], aggressive: false, speed: 0.755}
      - {start: [2.287, -4.299], goal: [7.819, 1.337], aggressive: false, speed: 0.888}
  - name: test_000161_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.077, 0.0], [3.478, -4.433]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000161]
    static_positions: [[1.308, -2.625], [3.67, -2.532]]
    walkers:
      - {start: [3.835, -0.112], goal: [-2.0, -0.225], aggressive: false, speed: 0.883}
  - name: test_000162_straight_mixed
    group: straight
    path: {type: straight, length: 6.757}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000162]
    crowd_center: [2.895, 0.816]
    crowd_radius: 3.56
    start_offset: [-0.307, -0.492]
    walkers:
      - {start: [4.447, 0.088], goal: [8.257, 0.088], aggressive: false, speed: 0.328}
      - {start: [3.115, -0.12], goal: [8.257, -0.12], aggressive: false, speed: 0.564}
      - {start: [6.884, 0.127], goal: [-2.0, 0.127], aggressive: false, speed: 0.989}
      - {start: [11.543, 0.293], goal: [-2.0, 0.293], aggressive: false, speed: 0.746}
  - name: test_000163_straight_head_on_group
    group: straight
    path: {type: straight, length: 14.366}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000163]
    walkers:
      - {start: [14.932, -0.202], goal: [-2.0, -0.202], aggressive: true, speed: 0.987}
      - {start: [14.738, -1.074], goal: [-2.0, -1.074], aggressive: false, speed: 0.987}
  - name: test_000164_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.638, 0.0], [8.915, -1.5]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000164]
    start_offset: [0.319, -0.184]
    walkers:
      - {start: [4.19, 0.174], goal: [-2.0, 0.174], aggressive: false, speed: 0.807}
      - {start: [13.084, -3.251], goal: [-2.0, 0.143], via: [[5.92, 0.029], [4.894, 0.143]], aggressive: false, speed: 0.617}
      - {start: [11.659, -3.144], goal: [-2.0, -0.353], via: [[5.564, -0.362]], aggressive: false, speed: 0.714}
  - name: test_000165_straight_crowd
    group: straight
    path: {type: straight, length: 12.374}
    static: 0
    regular: 4
    aggressive: 2
    seeds: [30000000165]
    crowd_center: [6.535, -0.897]
    crowd_radius: 4.328
  - name: test_000166_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.324, 0.0], [2.706, 0.019], [3.085, 0.077], [3.456, 0.173], [3.815, 0.306], [4.159, 0.474], [4.484, 0.676], [4.787, 0.91], [5.065, 1.174], [5.315, 1.464], [5.535, 1.778], [5.721, 2.112], [5.873, 2.464], [5.989, 2.829], [6.067, 3.204], [6.107, 3.585], [6.242, 6.089], [6.28, 6.465], [6.354, 6.836], [6.462, 7.198], [6.604, 7.548], [6.779, 7.883], [6.984, 8.2], [7.219, 8.496], [7.481, 8.769], [7.767, 9.015], [8.075, 9.234], [8.403, 9.422], [8.747, 9.578], [9.104, 9.702], [9.471, 9.79], [9.845, 9.844], [10.223, 9.862], [11.787, 9.862]]}
    static: 0
    regular: 4
    aggressive: 1
    seeds: [30000000166]
    crowd_center: [6.614, 6.475]
    crowd_radius: 4.692
    start_offset: [0.332, 0.361]
  - name: test_000167_straight_empty
    group: straight
    path: {type: straight, length: 9.308}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000167]
  - name: test_000168_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.938, 0.0], [5.324, 2.708]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000168]
    static_positions: [[1.259, 1.407], [1.814, -1.418], [2.398, 1.407], [3.433, 2.118], [6.129, 1.301]]
    start_offset: [0.267, 0.484]
  - name: test_000169_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.714, 0.0], [2.105, -0.014], [2.494, -0.055], [2.879, -0.124], [3.259, -0.22], [3.63, -0.343], [3.992, -0.492], [4.343, -0.665], [4.68, -0.864], [5.002, -1.085], [5.308, -1.329], [5.596, -1.594], [5.865, -1.879], [6.112, -2.182], [6.338, -2.501], [6.54, -2.836], [6.718, -3.185], [6.871, -3.545], [6.999, -3.915], [7.099, -4.293], [7.173, -4.677], [7.219, -5.066], [7.421, -7.496], [7.474, -7.879], [7.566, -8.253], [7.698, -8.616], [7.868, -8.962], [8.073, -9.289], [8.312, -9.592], [8.582, -9.868], [8.879, -10.114], [9.201, -10.327], [9.543, -10.505], [9.903, -10.645], [10.275, -10.746], [10.656, -10.807], [11.042, -10.828], [13.411, -10.828]]}
    static: 0
    regular: 5
    aggressive: 0
    seeds: [30000000169]
    crowd_center: [7.741, -6.197]
    crowd_radius: 4.79
    start_offset: [-0.242, -0.436]
    walkers:
      - {start: [7.322, -7.37], goal: [-2.0, -0.088], via: [[7.058, -4.545], [6.811, -3.643], [6.416, -2.802], [5.88, -2.037], [5.226, -1.377], [4.462, -0.838], [3.619, -0.437], [2.723, -0.186]], aggressive: false, speed: 0.625}
      - {start: [11.618, -10.987], goal: [-2.0, -0.159], via: [[10.626, -10.962], [9.656, -10.719], [8.778, -10.231], [8.056, -9.523], [7.546, -8.651], [7.286, -7.68], [7.026, -4.783], [6.815, -3.871], [6.447, -3.003], [5.938, -2.22], [5.293, -1.532], [4.546, -0.969], [3.702, -0.544], [2.802, -0.273], [1.869, -0.164]], aggressive: true, speed: 0.607}
  - name: test_000170_straight_head_on
    group: straight
    path: {type: straight, length: 12.911}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000170]
    walkers:
      - {start: [7.606, -0.247], goal: [-2.0, -0.247], aggressive: false, speed: 0.721}
      - {start: [10.676, -0.356], goal: [-2.0, -0.356], aggressive: false, speed: 0.65}
      - {start: [9.086, 0.073], goal: [-2.0, 0.073], aggressive: true, speed: 0.806}
  - name: test_000171_circle_mixed
    group: circle
    path: {type: circle, diameter: 7.829, clockwise: false}
    static: 0
    regular: 0
    aggressive: 2
    seeds: [30000000171]
    crowd_center: [-3.426, 5.546]
    crowd_radius: 3.86
    walkers:
      - {start: [1.618, 3.494], goal: [-7.077, -1.28], aggressive: false, speed: 0.857}
      - {start: [-7.81, -2.074], goal: [1.783, 3.193], aggressive: false, speed: 0.875}
      - {start: [3.786, 3.229], goal: [1.501, 0.028], via: [[3.837, 4.191], [3.649, 5.136], [3.229, 6.007], [2.608, 6.744], [1.823, 7.303], [0.924, 7.649], [-0.033, 7.761], [-0.988, 7.632], [-1.881, 7.27], [-2.655, 6.698], [-3.264, 5.951], [-3.668, 5.076], [-3.841, 4.128], [-3.774, 3.167], [-3.471, 2.253], [-2.946, 1.44], [-2.239, 0.786], [-1.391, 0.328], [-0.457, 0.095]], aggressive: false, speed: 0.545}
  - name: test_000172_circle_crowd
    group: circle
    path: {type: circle, diameter: 5.622, clockwise: true}
    static: 0
    regular: 3
    aggressive: 3
    seeds: [30000000172]
    crowd_center: [0.982, -4.869]
    crowd_radius: 3.863
  - name: test_000173_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.287, 0.0], [1.669, 0.018], [2.048, 0.074], [2.42, 0.165], [2.781, 0.292], [3.128, 0.453], [3.459, 0.646], [3.769, 0.871], [4.056, 1.124], [4.317, 1.404], [4.551, 1.707], [4.754, 2.032], [4.924, 2.375], [5.061, 2.732], [5.163, 3.101], [5.229, 3.478], [5.259, 3.86], [5.251, 4.243], [5.207, 4.623], [5.079, 5.397], [5.034, 5.783], [5.026, 6.171], [5.056, 6.558], [5.123, 6.941], [5.226, 7.315], [5.365, 7.678], [5.538, 8.025], [5.744, 8.355], [5.981, 8.663], [6.246, 8.946], [6.537, 9.203], [6.852, 9.431], [7.187, 9.627], [7.539, 9.79], [7.905, 9.919], [8.283, 10.012], [8.667, 10.068], [9.055, 10.086], [11.568, 10.086]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000173]
    static_positions: [[4.542, 9.791], [5.056, 10.711], [3.909, 10.689]]
    start_offset: [-0.306, 0.012]
  - name: test_000174_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.483, 0.0], [2.865, 0.021], [3.242, 0.085], [3.61, 0.19], [3.964, 0.336], [4.299, 0.52], [4.612, 0.74], [4.898, 0.993], [5.155, 1.277], [5.378, 1.588], [5.566, 1.921], [5.715, 2.274], [5.824, 2.64], [5.891, 3.017], [6.064, 4.429], [6.128, 4.819], [6.223, 5.204], [6.349, 5.579], [6.504, 5.943], [6.688, 6.294], [6.9, 6.628], [7.138, 6.944], [7.401, 7.241], [7.687, 7.515], [7.993, 7.765], [8.319, 7.99], [8.662, 8.188], [9.02, 8.357], [9.39, 8.497], [9.77, 8.608], [10.158, 8.687], [10.551, 8.734], [10.947, 8.75], [13.619, 8.75]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000174]
    static_positions: [[7.014, 1.204], [8.212, 1.394], [10.68, 9.535], [9.914, 10.372]]
    start_offset: [-0.261, -0.355]
    walkers:
      - {start: [6.243, 4.986], goal: [-2.0, -0.071], via: [[5.973, 3.104], [5.744, 2.16], [5.271, 1.316], [4.578, 0.63], [3.729, 0.163], [2.779, -0.055]], aggressive: false, speed: 0.937}
      - {start: [11.359, 8.399], goal: [-2.0, -0.351], via: [[10.433, 8.366], [9.547, 8.176], [8.734, 7.824], [7.99, 7.308], [7.371, 6.67], [6.88, 5.904], [6.552, 5.064], [6.052, 2.189], [5.563, 1.244], [4.821, 0.46], [3.915, -0.064], [2.891, -0.325]], aggressive: false, speed: 0.721}
      - {start: [12.619, 8.403], goal: [-2.0, -0.347], via: [[10.667, 8.392], [9.78, 8.25], [8.916, 7.924], [8.151, 7.447], [7.485, 6.813], [6.963, 6.073], [6.595, 5.222], [6.094, 2.332], [5.633, 1.354], [4.922, 0.552], [3.993, -0.027], [2.962, -0.311]], aggressive: false, speed: 0.604}
      - {start: [12.707, 13.319], goal: [10.822, 3.971], aggressive: true, speed: 0.889}
      - {start: [10.427, 2.209], goal: [12.668, 13.326], aggressive: false, speed: 0.73}
  - name: test_000175_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.233, -4.303], [6.437, -4.978]]}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [30000000175]
    crowd_center: [3.455, -1.23]
    crowd_radius: 4.162
    start_offset: [0.125, -0.466]
  - name: test_000176_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.15, 0.0], [2.53, -0.014], [2.907, -0.058], [3.279, -0.129], [3.645, -0.229], [4.003, -0.356], [4.349, -0.51], [4.684, -0.69], [5.003, -0.895], [5.306, -1.124], [5.591, -1.374], [5.855, -1.646], [6.099, -1.937], [6.32, -2.246], [6.516, -2.57], [6.688, -2.909], [6.833, -3.259], [7.269, -4.439], [7.423, -4.8], [7.609, -5.145], [7.826, -5.471], [8.073, -5.775], [8.348, -6.055], [8.647, -6.308], [8.969, -6.532], [9.31, -6.725], [9.667, -6.885], [10.039, -7.011], [10.42, -7.102], [10.808, -7.157], [11.199, -7.175], [12.62, -7.175]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000176]
    static_positions: [[5.845, -0.541], [6.924, -0.944]]
    start_offset: [0.001, -0.075]
    walkers:
      - {start: [5.878, -2.045], goal: [14.12, -7.412], via: [[6.385, -2.835], [7.103, -4.652], [7.596, -5.553], [8.301, -6.325], [9.152, -6.908], [10.134, -7.277], [11.154, -7.409]], aggressive: false, speed: 0.439}
      - {start: [2.901, -0.348], goal: [14.12, -7.459], via: [[3.784, -0.58], [4.598, -0.973], [5.332, -1.526], [5.939, -2.202], [6.414, -2.996], [7.109, -4.787], [7.635, -5.682], [8.345, -6.425], [9.221, -6.995], [10.185, -7.338], [11.199, -7.458]], aggressive: false, speed: 0.578}
      - {start: [3.921, -0.441], goal: [14.12, -7.283], via: [[4.757, -0.866], [5.503, -1.444], [6.12, -2.152], [6.592, -2.965], [7.289, -4.761], [7.8, -5.608], [8.486, -6.313], [9.321, -6.847], [10.248, -7.172], [11.228, -7.283]], aggressive: false, speed: 0.548}
      - {start: [5.292, -1.29], goal: [-2.0, -0.134], via: [[4.532, -0.761], [3.679, -0.385], [2.773, -0.178]], aggressive: false, speed: 0.955}
      - {start: [4.812, -2.016], goal: [-2.0, -0.996], via: [[4.15, -1.531], [3.471, -1.224], [2.713, -1.04]], aggressive: false, speed: 0.955}
      - {start: [4.223, -2.645], goal: [-2.0, -1.858], via: [[3.163, -2.029], [2.568, -1.89]], aggressive: false, speed: 0.955}
  - name: test_000177_straight_mixed
    group: straight
    path: {type: straight, length: 7.669}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000177]
    walkers:
      - {start: [3.835, 4.417], goal: [5.775, -4.335], aggressive: false, speed: 0.733}
      - {start: [5.603, -5.353], goal: [3.456, 4.333], aggressive: false, speed: 0.867}
      - {start: [3.514, 6.306], goal: [5.868, -4.314], aggressive: false, speed: 0.81}
      - {start: [2.5, 7.061], goal: [5.061, -4.493], aggressive: false, speed: 0.786}
      - {start: [2.927, 8.136], goal: [5.695, -4.353], aggressive: false, speed: 0.757}
      - {start: [6.895, -8.987], goal: [3.92, 4.436], aggressive: false, speed: 0.838}
      - {start: [2.932, 10.098], goal: [6.114, -4.26], aggressive: false, speed: 0.877}
      - {start: [9.464, 0.181], goal: [-2.0, 0.181], aggressive: true, speed: 0.733}
  - name: test_000178_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.177, 0.0], [5.823, -1.564], [8.457, 1.077]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000178]
    start_offset: [-0.246, 0.426]
    walkers:
      - {start: [2.197, 3.994], goal: [2.429, -4.006], aggressive: false, speed: 0.701}
      - {start: [2.321, -5.015], goal: [2.059, 3.99], aggressive: false, speed: 0.724}
      - {start: [2.284, 6.008], goal: [2.575, -4.002], aggressive: false, speed: 0.711}
      - {start: [2.664, -7.017], goal: [2.344, 3.998], aggressive: true, speed: 0.794}
      - {start: [2.028, 8.012], goal: [2.377, -4.008], aggressive: true, speed: 0.927}
      - {start: [2.964, -9.019], goal: [2.585, 4.005], aggressive: false, speed: 0.902}
      - {start: [1.969, 10.022], goal: [2.376, -4.008], aggressive: true, speed: 0.747}
      - {start: [3.234, -11.023], goal: [2.798, 4.011], aggressive: false, speed: 0.98}
  - name: test_000179_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.217, 0.0], [6.748, 1.879], [3.721, 6.443], [-0.887, 7.765]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000179]
    static_positions: [[1.195, 8.097], [1.761, 8.891], [0.961, 9.615], [0.252, 8.611]]
  - name: test_000180_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 5.942, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000180]
    walkers:
      - {start: [2.566, -4.813], goal: [-1.992, 0.257], via: [[3.015, -3.914], [3.16, -2.931], [2.986, -1.941], [2.511, -1.055], [1.782, -0.362], [0.884, 0.062]], aggressive: false, speed: 0.689}
      - {start: [3.37, -5.289], goal: [-1.961, 1.187], via: [[3.929, -4.105], [4.086, -2.805], [3.852, -1.593], [3.218, -0.448], [2.256, 0.44], [1.136, 0.959], [-0.089, 1.124]], aggressive: false, speed: 0.689}
      - {start: [4.244, -5.654], goal: [-1.93, 2.117], via: [[4.841, -4.303], [5.013, -2.699], [4.668, -1.122], [3.928, 0.156], [2.733, 1.24], [1.256, 1.89]], aggressive: true, speed: 0.689}
  - name: test_000181_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.572, 0.0], [7.34, 2.323]]}
    static: 5
    regular: 2
    aggressive: 0
    seeds: [30000000181]
    static_positions: [[3.323, -1.22], [2.65, -0.05], [3.406, -0.14], [8.566, -0.165], [3.137, 2.222]]
    crowd_center: [5.975, -0.106]
    crowd_radius: 4.846
    start_offset: [0.053, -0.04]
  - name: test_000182_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.279, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000182]
    static_positions: [[4.376, -1.294], [1.522, -2.751], [4.763, -3.075], [4.302, -5.161], [1.309, -4.068], [3.228, -6.608]]
    start_offset: [0.214, -0.339]
    walkers:
      - {start: [2.879, -2.683], goal: [1.506, -0.176], via: [[2.879, -3.595], [2.597, -4.463], [2.061, -5.201], [1.323, -5.738], [0.455, -6.02], [-0.458, -6.019], [-1.338, -5.73], [-2.073, -5.19], [-2.605, -4.448], [-2.882, -3.579], [-2.876, -2.666], [-2.589, -1.8], [-2.048, -1.066], [-1.307, -0.534], [-0.437, -0.258]], aggressive: false, speed: 0.679}
      - {start: [2.952, -4.452], goal: [-1.996, 0.156], via: [[3.205, -3.545], [3.188, -2.609], [2.898, -1.713], [2.365, -0.937], [1.634, -0.352], [0.761, 0.001]], aggressive: false, speed: 0.909}
      - {start: [-0.024, -5.909], goal: [-2.011, -0.304], via: [[0.836, -5.78], [1.614, -5.391], [2.233, -4.779], [2.631, -4.006], [2.77, -3.148], [2.636, -2.288], [2.243, -1.512], [1.628, -0.897], [0.852, -0.503], [-0.031, -0.367]], aggressive: false, speed: 0.792}
  - name: test_000183_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.757, 0.0], [3.133, -0.019], [3.506, -0.074], [3.871, -0.166], [4.226, -0.294], [4.566, -0.456], [4.889, -0.65], [5.191, -0.876], [5.47, -1.13], [5.722, -1.411], [5.945, -1.714], [6.137, -2.039], [6.296, -2.38], [6.421, -2.736], [6.51, -3.102], [6.562, -3.476], [6.578, -3.852], [6.556, -4.228], [6.386, -5.822], [6.362, -6.201], [6.372, -6.58], [6.415, -6.957], [6.491, -7.329], [6.6, -7.692], [6.74, -8.045], [6.911, -8.383], [7.111, -8.706], [7.339, -9.009], [7.593, -9.291], [7.87, -9.55], [8.169, -9.783], [8.488, -9.989], [8.823, -10.166], [9.173, -10.313], [9.535, -10.428], [9.905, -10.512], [10.281, -10.562], [10.66, -10.578], [12.162, -10.578]]}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000183]
    crowd_center: [5.746, -6.065]
    crowd_radius: 3.814
  - name: test_000184_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.683, 0.0], [4.033, 3.644]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000184]
    static_positions: [[2.572, -1.616], [7.035, 1.601], [4.753, 2.14], [2.801, -0.038]]
    start_offset: [0.101, 0.124]
  - name: test_000185_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.745, 0.0], [2.809, 3.999], [7.378, 2.696], [9.086, 0.372]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000185]
    static_positions: [[7.346, 0.609], [7.097, 1.367], [7.818, 2.042], [5.889, 3.082], [4.863, 5.582]]
    start_offset: [0.355, -0.113]
  - name: test_000186_straight_empty
    group: straight
    path: {type: straight, length: 5.329}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000186]
    start_offset: [0.485, 0.217]
  - name: test_000187_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.433, 0.0], [2.81, 0.015], [3.186, 0.059], [3.557, 0.132], [3.921, 0.235], [4.275, 0.365], [4.619, 0.522], [4.949, 0.706], [5.264, 0.915], [5.562, 1.149], [5.84, 1.404], [6.098, 1.681], [6.333, 1.977], [6.578, 2.282], [6.848, 2.566], [7.141, 2.825], [7.455, 3.059], [7.788, 3.265], [8.137, 3.442], [8.5, 3.588], [8.874, 3.703], [9.256, 3.786], [9.644, 3.836], [10.035, 3.852], [12.842, 3.852]]}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [30000000187]
    static_positions: [[1.078, 1.529], [1.58, -1.602], [1.976, 1.433], [2.558, -1.607], [2.824, 1.542], [3.864, -1.396], [5.055, -0.967], [4.114, 1.939], [6.178, -0.219]]
    walkers:
      - {start: [4.221, 0.143], goal: [14.342, 3.662], via: [[5.103, 0.583], [5.88, 1.183], [7.152, 2.582], [7.896, 3.104], [8.727, 3.459], [9.614, 3.639]], aggressive: false, speed: 0.439}
      - {start: [5.632, 1.543], goal: [14.342, 4.095], via: [[6.906, 2.941], [7.716, 3.5], [8.634, 3.884], [9.611, 4.073]], aggressive: false, speed: 0.531}
  - name: test_000188_circle_along
    group: circle
    path: {type: circle, diameter: 8.697, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000188]
    start_offset: [-0.068, 0.066]
    walkers:
      - {start: [4.3, -3.399], goal: [1.498, 0.091], via: [[4.404, -4.401], [4.276, -5.401], [3.925, -6.346], [3.368, -7.186], [2.635, -7.877], [1.764, -8.384], [0.801, -8.679], [-0.205, -8.748], [-1.2, -8.586], [-2.132, -8.202], [-2.952, -7.617], [-3.618, -6.86], [-4.094, -5.972], [-4.356, -4.999], [-4.39, -3.992], [-4.194, -3.003], [-3.778, -2.085], [-3.164, -1.286], [-2.385, -0.646], [-1.481, -0.201], [-0.5, 0.027]], aggressive: false, speed: 0.587}
      - {start: [4.489, -4.185], goal: [1.496, 0.179], via: [[4.415, -5.176], [4.126, -6.127], [3.638, -6.986], [2.968, -7.721], [2.154, -8.291], [1.234, -8.668], [0.254, -8.834], [-0.738, -8.78], [-1.689, -8.512], [-2.563, -8.038], [-3.311, -7.384], [-3.898, -6.582], [-4.294, -5.67], [-4.48, -4.693], [-4.447, -3.706], [-4.196, -2.744], [-3.74, -1.861], [-3.102, -1.099], [-2.312, -0.496], [-1.408, -0.082], [-0.442, 0.122]], aggressive: false, speed: 0.387}
      - {start: [2.773, -1.339], goal: [1.505, -0.221], via: [[3.377, -2.037], [3.81, -2.852], [4.049, -3.744], [4.08, -4.679], [3.902, -5.585], [3.525, -6.428], [2.969, -7.165], [2.262, -7.759], [1.44, -8.179], [0.545, -8.404], [-0.378, -8.423], [-1.282, -8.235], [-2.121, -7.849], [-2.851, -7.284], [-3.437, -6.57], [-3.848, -5.744], [-4.063, -4.846], [-4.071, -3.922], [-3.868, -3.009], [-3.469, -2.176], [-2.894, -1.454], [-2.172, -0.879], [-1.339, -0.481], [-0.438, -0.279]], aggressive: false, speed: 0.406}
  - name: test_000189_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.907, 0.0], [4.619, 3.99], [8.53, 4.664], [9.681, 1.057]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000189]
    start_offset: [-0.017, -0.076]
  - name: test_000190_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.915, 0.0], [3.306, -0.016], [3.694, -0.063], [4.077, -0.142], [4.452, -0.252], [4.817, -0.392], [5.17, -0.561], [5.508, -0.759], [5.828, -0.983], [6.13, -1.232], [6.41, -1.505], [6.667, -1.8], [6.899, -2.114], [7.105, -2.447], [7.283, -2.795], [7.432, -3.156], [7.552, -3.529], [7.641, -3.91], [7.698, -4.297], [7.724, -4.687], [7.786, -7.097], [7.82, -7.493], [7.901, -7.882], [8.027, -8.259], [8.197, -8.618], [8.408, -8.955], [8.658, -9.264], [8.942, -9.541], [9.258, -9.783], [9.6, -9.985], [9.963, -10.146], [10.343, -10.262], [10.734, -10.333], [11.131, -10.356], [12.278, -10.356]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000190]
    static_positions: [[9.196, -7.586], [6.824, -9.024], [8.019, -10.565], [10.117, -8.663], [9.522, -11.445], [10.874, -8.94], [11.416, -11.764]]
    start_offset: [-0.092, -0.353]
    walkers:
      - {start: [11.748, -10.394], goal: [-1.5, -0.038], via: [[10.789, -10.373], [9.858, -10.139], [9.029, -9.655], [8.368, -8.955], [7.933, -8.098], [7.753, -7.155], [7.657, -4.297], [7.462, -3.372], [7.091, -2.502], [6.553, -1.727], [5.873, -1.07], [5.079, -0.559], [4.197, -0.217], [3.267, -0.055]], aggressive: false, speed: 0.725}
  - name: test_000191_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.57, 0.0], [6.678, 3.844], [10.041, 1.679], [10.938, -1.537]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000191]
    static_positions: [[10.079, 4.185], [9.484, 5.147], [3.826, 2.647], [2.822, 2.386], [3.172, 1.43], [4.155, 1.635], [12.403, 2.128], [12.512, 1.1]]
  - name: test_000192_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.015, 0.0], [1.413, 0.013], [1.809, 0.054], [2.201, 0.121], [2.588, 0.214], [2.968, 0.333], [3.339, 0.477], [3.699, 0.647], [4.047, 0.84], [4.381, 1.056], [4.7, 1.294], [5.002, 1.553], [5.286, 1.832], [5.55, 2.13], [5.794, 2.445], [6.015, 2.775], [7.408, 5.009], [7.623, 5.321], [7.866, 5.612], [8.134, 5.879], [8.426, 6.12], [8.739, 6.334], [9.07, 6.517], [9.417, 6.67], [9.776, 6.79], [10.145, 6.876], [10.52, 6.929], [10.898, 6.946], [13.808, 6.946]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000192]
    start_offset: [0.005, 0.025]
    walkers:
      - {start: [15.305, 6.747], goal: [-2.0, -0.199], via: [[10.526, 6.729], [9.625, 6.53], [8.803, 6.134], [8.093, 5.558], [5.995, 2.388], [5.354, 1.621], [4.606, 0.976], [3.754, 0.453], [2.838, 0.084], [1.875, -0.136]], aggressive: true, speed: 0.768}
      - {start: [15.315, 5.771], goal: [-2.0, -1.175], via: [[10.671, 5.763], [9.942, 5.606], [9.326, 5.309], [8.787, 4.87], [6.809, 1.849], [6.044, 0.929], [5.193, 0.195], [4.174, -0.429], [3.132, -0.847], [2.038, -1.099]], aggressive: false, speed: 0.768}
      - {start: [15.422, 4.794], goal: [-2.0, -2.152], via: [[10.689, 4.782], [9.903, 4.518], [7.646, 1.343], [6.759, 0.263], [5.806, -0.566], [4.742, -1.235], [3.448, -1.772], [2.219, -2.059]], aggressive: false, speed: 0.768}
  - name: test_000193_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.898, 0.0], [7.097, 2.754], [12.509, 3.43], [13.801, 0.521]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000193]
    static_positions: [[14.819, 2.99], [15.558, 3.732], [14.467, 4.044], [10.103, 0.506], [9.892, 1.65], [9.017, 0.772]]
  - name: test_000194_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.365, 0.0], [7.017, 4.621], [5.337, 10.268], [1.74, 12.485]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000194]
    static_positions: [[4.148, 6.825], [7.314, 1.767], [7.643, 9.954], [3.722, 3.699], [6.289, 7.072], [7.907, 8.51]]
    start_offset: [-0.021, -0.365]
  - name: test_000195_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.322, 0.0], [1.722, 0.018], [2.118, 0.072], [2.507, 0.161], [2.887, 0.285], [3.254, 0.442], [3.606, 0.632], [3.939, 0.852], [4.251, 1.102], [4.539, 1.379], [4.802, 1.68], [5.036, 2.004], [5.24, 2.347], [5.412, 2.708], [5.552, 3.082], [6.454, 5.888], [6.583, 6.246], [6.737, 6.594], [6.915, 6.931], [7.116, 7.254], [7.339, 7.563], [7.583, 7.855], [7.847, 8.129], [8.129, 8.385], [8.429, 8.62], [8.744, 8.833], [9.074, 9.024], [9.416, 9.191], [9.769, 9.334], [10.131, 9.452], [10.5, 9.544], [10.875, 9.61], [11.254, 9.65], [11.634, 9.664], [14.026, 9.664]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000195]
    walkers:
      - {start: [15.867, 10.04], goal: [-2.0, 0.376], via: [[10.822, 9.98], [9.794, 9.737], [8.811, 9.306], [7.933, 8.706], [7.18, 7.959], [6.567, 7.077], [6.137, 6.115], [5.217, 3.269], [4.849, 2.424], [4.312, 1.691], [3.622, 1.093], [2.82, 0.665], [1.937, 0.426]], aggressive: false, speed: 0.723}
      - {start: [15.88, 11.018], goal: [-2.0, 1.354], via: [[11.887, 11.018], [10.677, 10.947], [9.495, 10.669], [8.329, 10.157], [7.306, 9.458], [6.435, 8.593], [5.705, 7.54], [5.215, 6.443], [4.296, 3.599], [4.01, 2.928], [3.612, 2.375], [3.085, 1.911], [2.487, 1.585], [1.807, 1.396]], aggressive: false, speed: 0.723}
      - {start: [15.786, 11.997], goal: [-2.0, 2.333], via: [[11.81, 11.997], [10.45, 11.902], [9.122, 11.576], [7.782, 10.972], [6.626, 10.164], [5.647, 9.177], [4.815, 7.95], [4.275, 6.719], [3.152, 3.4], [2.525, 2.714], [1.659, 2.364]], aggressive: false, speed: 0.723}
      - {start: [5.397, 2.714], goal: [15.526, 9.676], via: [[6.586, 6.277], [7.015, 7.114], [7.58, 7.865], [8.266, 8.507], [9.053, 9.023], [9.916, 9.394], [10.83, 9.612]], aggressive: true, speed: 0.65}
  - name: test_000196_straight_standing
    group: straight
    path: {type: straight, length: 13.287}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000196]
    static_positions: [[8.048, -1.325]]
  - name: test_000197_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.977, 0.0], [6.306, 2.714], [6.643, 7.348]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000197]
    static_positions: [[5.937, 5.112], [5.113, 5.739], [4.595, 4.888], [5.398, 4.274], [3.817, 4.949], [3.462, 4.043], [4.508, 4.068]]
    start_offset: [0.269, -0.131]
  - name: test_000198_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.522, 0.0], [5.656, -3.637], [8.728, -2.846], [9.926, 1.199]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000198]
    static_positions: [[3.356, -2.415], [5.955, -1.493]]
    start_offset: [0.339, -0.251]
  - name: test_000199_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.637, 0.0], [3.017, -0.018], [3.394, -0.071], [3.764, -0.159], [4.125, -0.281], [4.472, -0.437], [4.803, -0.624], [5.115, -0.841], [5.406, -1.087], [5.673, -1.358], [5.913, -1.654], [6.124, -1.97], [6.305, -2.305], [6.454, -2.655], [6.569, -3.018], [6.65, -3.389], [6.696, -3.767], [6.707, -4.147], [6.682, -4.527], [6.655, -4.914], [6.663, -5.302], [6.706, -5.688], [6.782, -6.068], [6.891, -6.44], [7.033, -6.801], [7.207, -7.148], [7.41, -7.479], [7.642, -7.79], [7.9, -8.079], [8.183, -8.344], [8.489, -8.583], [8.814, -8.795], [9.157, -8.976], [9.515, -9.127], [9.884, -9.245], [10.263, -9.33], [10.647, -9.382], [11.035, -9.399], [12.74, -9.399]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000199]
    walkers:
      - {start: [8.672, -8.934], goal: [-2.0, -0.197], via: [[7.871, -8.322], [7.218, -7.541], [6.761, -6.646], [6.507, -5.675], [6.49, -3.723], [6.3, -2.819], [5.906, -1.998], [5.321, -1.284], [4.589, -0.729], [3.736, -0.357], [2.837, -0.206]], aggressive: false, speed: 0.651}
  - name: test_000200_circle_mixed
    group: circle
    path: {type: circle, diameter: 5.082, clockwise: false}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [30000000200]
    static_positions: [[-1.079, 3.037], [-3.704, 3.822], [-3.82, 2.647], [-3.763, 1.237], [-1.018, 2.002], [-3.156, 0.146], [-2.499, 5.358], [-1.433, 5.585], [-2.266, 6.285]]
    walkers:
      - {start: [4.496, 6.916], goal: [0.18, 1.586], aggressive: false, speed: 0.969}
      - {start: [-1.497, -0.233], goal: [3.99, 7.09], aggressive: false, speed: 0.975}
  - name: test_000201_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.228, -3.586], [6.191, -4.128]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000201]
    static_positions: [[4.141, -6.124], [4.99, -5.456], [3.851, -5.115], [5.55, -1.518], [6.631, -1.631], [6.143, -0.656]]
    start_offset: [0.28, 0.228]
  - name: test_000202_straight_crossing
    group: straight
    path: {type: straight, length: 7.762}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000202]
    walkers:
      - {start: [6.826, 4.073], goal: [2.502, -3.972], aggressive: false, speed: 0.888}
      - {start: [2.079, -4.474], goal: [6.706, 4.137], aggressive: false, speed: 0.911}
  - name: test_000203_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.331, 0.0], [1.729, 0.02], [2.123, 0.079], [2.509, 0.177], [2.883, 0.313], [3.242, 0.485], [3.582, 0.693], [3.9, 0.933], [4.193, 1.203], [4.457, 1.501], [4.69, 1.824], [4.89, 2.168], [5.055, 2.531], [5.183, 2.908], [5.273, 3.296], [5.324, 3.691], [5.336, 4.089], [5.285, 6.505], [5.302, 6.874], [5.367, 7.237], [5.48, 7.588], [5.638, 7.922], [5.839, 8.231], [6.079, 8.511], [6.355, 8.757], [6.66, 8.964], [6.99, 9.13], [7.338, 9.25], [7.7, 9.323], [8.068, 9.347], [9.324, 9.347]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000203]
    walkers:
      - {start: [11.487, 9.117], goal: [-2.0, -0.23], via: [[7.547, 9.057], [6.71, 8.719], [6.039, 8.109], [5.627, 7.29], [5.518, 6.37], [5.509, 3.332], [5.214, 2.323], [4.678, 1.415], [3.935, 0.671], [3.03, 0.129], [2.023, -0.169]], aggressive: true, speed: 0.792}
      - {start: [11.395, 8.121], goal: [-2.0, -1.226], via: [[7.678, 8.067], [6.825, 7.493], [6.481, 3.111], [6.105, 1.877], [5.43, 0.762], [4.513, -0.14], [3.383, -0.802], [2.152, -1.156]], aggressive: false, speed: 0.792}
      - {start: [11.485, 7.125], goal: [-2.0, -2.222], via: [[7.827, 7.071], [7.551, 4.415], [7.467, 2.971], [7.026, 1.498], [6.222, 0.158], [5.134, -0.919], [3.779, -1.716], [2.318, -2.138]], aggressive: false, speed: 0.792}
  - name: test_000204_straight_groups
    group: straight
    path: {type: straight, length: 12.029}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000204]
    static_positions: [[4.199, -0.58], [5.287, -0.975]]
  - name: test_000205_straight_crossing
    group: straight
    path: {type: straight, length: 5.515}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000205]
    start_offset: [-0.348, 0.072]
    walkers:
      - {start: [1.512, 4.089], goal: [2.952, -4.196], aggressive: false, speed: 0.831}
      - {start: [3.754, -4.828], goal: [2.184, 4.206], aggressive: false, speed: 0.93}
      - {start: [1.108, 5.561], goal: [2.808, -4.221], aggressive: false, speed: 0.899}
      - {start: [1.881, 6.467], goal: [3.712, -4.064], aggressive: false, speed: 0.965}
      - {start: [1.365, 7.148], goal: [3.326, -4.132], aggressive: false, speed: 0.853}
      - {start: [3.705, -7.922], goal: [1.614, 4.107], aggressive: false, speed: 0.722}
      - {start: [1.009, 8.629], goal: [3.23, -4.148], aggressive: false, speed: 0.963}
  - name: test_000206_straight_mixed
    group: straight
    path: {type: straight, length: 14.944}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000206]
    static_positions: [[8.719, -0.943], [11.754, -0.034], [9.611, -0.022], [5.791, 1.185], [5.092, 0.134]]
    start_offset: [-0.108, 0.089]
  - name: test_000207_straight_crowd
    group: straight
    path: {type: straight, length: 11.975}
    static: 0
    regular: 3
    aggressive: 0
    seeds: [30000000207]
    crowd_center: [7.427, -0.727]
    crowd_radius: 3.609
    start_offset: [0.379, 0.403]
  - name: test_000208_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.543, 0.0], [1.924, 0.016], [2.302, 0.064], [2.674, 0.145], [3.039, 0.256], [3.392, 0.398], [3.733, 0.569], [4.057, 0.769], [4.364, 0.995], [4.65, 1.247], [4.914, 1.521], [5.153, 1.818], [5.367, 2.133], [5.553, 2.465], [5.711, 2.812], [5.838, 3.171], [5.935, 3.54], [6.036, 3.91], [6.175, 4.268], [6.35, 4.609], [6.561, 4.931], [6.803, 5.228], [7.075, 5.499], [7.374, 5.74], [7.696, 5.948], [8.039, 6.122], [8.397, 6.259], [8.768, 6.358], [9.147, 6.418], [9.53, 6.438], [11.08, 6.438]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000208]
    static_positions: [[2.054, -0.017], [3.879, 0.535], [8.954, 5.494], [6.165, 3.736]]
    start_offset: [-0.105, -0.05]
  - name: test_000209_circle_along
    group: circle
    path: {type: circle, diameter: 4.036, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000209]
    walkers:
      - {start: [-0.133, -4.313], goal: [1.484, 0.356], via: [[-1.156, -4.004], [-1.944, -3.242], [-2.29, -2.203], [-2.115, -1.121], [-1.46, -0.242], [-0.499, 0.225]], aggressive: false, speed: 0.595}
      - {start: [2.252, -2.038], goal: [1.486, 0.31], via: [[1.972, -3.106], [1.218, -3.912], [0.172, -4.263], [-0.916, -4.075], [-1.783, -3.392], [-2.222, -2.38], [-2.127, -1.28], [-1.521, -0.358], [-0.549, 0.165]], aggressive: true, speed: 0.683}
  - name: test_000210_straight_head_on
    group: straight
    path: {type: straight, length: 5.98}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000210]
    walkers:
      - {start: [8.898, 0.316], goal: [-2.0, 0.316], aggressive: false, speed: 0.862}
      - {start: [4.37, -0.215], goal: [-2.0, -0.215], aggressive: false, speed: 0.627}
      - {start: [9.427, -0.354], goal: [-2.0, -0.354], aggressive: false, speed: 0.63}
  - name: test_000211_straight_along
    group: straight
    path: {type: straight, length: 9.034}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000211]
    walkers:
      - {start: [4.359, 0.184], goal: [10.534, 0.184], aggressive: true, speed: 0.409}
      - {start: [5.842, 0.27], goal: [10.534, 0.27], aggressive: true, speed: 0.648}
      - {start: [6.789, -0.15], goal: [10.534, -0.15], aggressive: true, speed: 0.649}
  - name: test_000212_straight_crossing
    group: straight
    path: {type: straight, length: 8.54}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000212]
    walkers:
      - {start: [5.933, 3.58], goal: [3.353, -3.376], aggressive: false, speed: 0.739}
      - {start: [6.36, 4.788], goal: [3.334, -3.369], aggressive: false, speed: 0.881}
      - {start: [6.951, 5.935], goal: [3.479, -3.423], aggressive: false, speed: 0.962}
  - name: test_000213_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 5.981, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000213]
    start_offset: [0.231, -0.309]
    walkers:
      - {start: [3.206, -4.071], goal: [-1.986, 0.461], via: [[3.383, -3.0], [3.212, -1.929], [2.712, -0.966], [1.953, -0.228], [0.978, 0.248], [-0.071, 0.397]], aggressive: false, speed: 0.713}
      - {start: [4.167, -4.137], goal: [-1.954, 1.399], via: [[4.317, -2.768], [4.059, -1.505], [3.385, -0.304], [2.369, 0.625], [1.198, 1.163], [-0.08, 1.336]], aggressive: false, speed: 0.713}
      - {start: [5.072, -4.387], goal: [-1.923, 2.337], via: [[5.253, -2.707], [4.947, -1.198], [4.123, 0.277], [2.875, 1.415], [1.477, 2.059], [-0.048, 2.275]], aggressive: false, speed: 0.713}
  - name: test_000214_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.913, 0.0], [3.308, -0.021], [3.698, -0.083], [4.08, -0.187], [4.448, -0.33], [4.8, -0.511], [5.13, -0.728], [5.435, -0.979], [5.712, -1.261], [5.958, -1.571], [6.17, -1.905], [6.345, -2.259], [6.482, -2.63], [6.578, -3.013], [6.634, -3.404], [6.697, -4.11], [6.748, -4.503], [6.829, -4.891], [6.94, -5.271], [7.08, -5.642], [7.249, -6.001], [7.445, -6.345], [7.667, -6.673], [7.914, -6.983], [8.185, -7.272], [8.477, -7.54], [8.79, -7.784], [9.12, -8.003], [9.467, -8.195], [9.827, -8.36], [10.199, -8.496], [10.581, -8.603], [10.97, -8.68], [11.363, -8.726], [11.759, -8.742], [14.626, -8.742]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000214]
    static_positions: [[8.121, -5.804], [6.689, -4.488], [12.953, -7.061], [10.768, -8.827]]
    walkers:
      - {start: [12.495, -5.437], goal: [4.293, -9.136], aggressive: false, speed: 0.854}
      - {start: [3.984, -9.958], goal: [12.751, -6.005], aggressive: true, speed: 0.8}
  - name: test_000215_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.157, 0.0], [1.517, 0.024], [1.87, 0.096], [2.211, 0.215], [2.533, 0.379], [2.829, 0.584], [3.096, 0.826], [4.556, 2.346], [4.826, 2.607], [5.114, 2.848], [5.419, 3.067], [5.739, 3.263], [6.073, 3.435], [6.419, 3.582], [6.774, 3.704], [7.137, 3.799], [7.506, 3.867], [7.88, 3.909], [8.255, 3.922], [10.342, 3.922]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000215]
    walkers:
      - {start: [5.336, 3.247], goal: [11.842, 4.12], via: [[6.199, 3.704], [7.13, 3.997], [8.09, 4.114]], aggressive: false, speed: 0.341}
  - name: test_000216_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.848, clockwise: false}
    static: 3
    regular: 3
    aggressive: 1
    seeds: [30000000216]
    static_positions: [[-2.103, 1.228], [0.558, 2.104], [0.855, 5.613]]
    crowd_center: [-1.115, 4.824]
    crowd_radius: 3.74
    walkers:
      - {start: [1.993, 4.374], goal: [-1.983, -0.449], via: [[2.593, 3.449], [2.788, 2.362], [2.547, 1.285], [1.927, 0.408], [0.993, -0.181], [-0.065, -0.369]], aggressive: false, speed: 0.72}
      - {start: [2.382, 5.301], goal: [-1.944, -1.395], via: [[3.334, 4.109], [3.73, 2.635], [3.503, 1.127], [2.693, -0.166], [1.433, -1.026], [0.042, -1.313]], aggressive: true, speed: 0.72}
      - {start: [3.063, 5.966], goal: [-1.905, -2.341], via: [[4.219, 4.454], [4.679, 2.607], [4.365, 0.73], [3.33, -0.867], [1.745, -1.921], [0.059, -2.26]], aggressive: true, speed: 0.72}
  - name: test_000217_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.932, 0.0], [6.204, 5.501], [1.383, 3.484]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000217]
    static_positions: [[5.875, 2.773], [4.089, 1.077]]
  - name: test_000218_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.001, 0.0], [4.762, 5.192], [-0.415, 6.484], [-3.791, 4.332]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000218]
    static_positions: [[-2.279, 5.208], [6.634, 3.046], [3.902, 2.989], [2.373, 5.734], [0.148, 3.877]]
    start_offset: [-0.422, 0.405]
    walkers:
      - {start: [2.637, 6.8], goal: [-2.0, -1.046], via: [[4.558, 6.32], [5.565, 4.305], [4.293, 0.555], [2.951, -1.046]], aggressive: true, speed: 0.702}
  - name: test_000219_circle_standing
    group: circle
    path: {type: circle, diameter: 4.466, clockwise: true}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000219]
    static_positions: [[0.15, -2.393], [-1.917, -3.699], [-0.47, -5.333], [2.386, -2.067]]
    start_offset: [0.198, -0.077]
  - name: test_000220_straight_groups
    group: straight
    path: {type: straight, length: 5.913}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000220]
    static_positions: [[3.367, 2.091], [2.251, 1.503], [3.239, 0.884]]
    start_offset: [0.343, -0.118]
  - name: test_000221_straight_standing
    group: straight
    path: {type: straight, length: 5.808}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000221]
    static_positions: [[3.727, 0.032], [2.138, 2.111], [3.07, 1.32], [2.873, -2.185], [4.5, 0.222]]
    start_offset: [0.17, 0.321]
  - name: test_000222_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.574, 0.0], [8.62, 1.686], [8.207, -2.293], [10.758, -6.057]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000222]
    static_positions: [[6.465, 1.484], [6.046, 2.484], [5.112, 2.241], [5.518, 1.192]]
  - name: test_000223_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.827, 0.0], [4.72, 5.046]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000223]
    static_positions: [[5.48, 3.102], [4.455, 2.631], [5.484, 2.048]]
    start_offset: [0.161, -0.256]
  - name: test_000224_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.954, clockwise: true}
    static: 0
    regular: 3
    aggressive: 3
    seeds: [30000000224]
    crowd_center: [-0.032, -5.72]
    crowd_radius: 3.965
    walkers:
      - {start: [-0.14, -5.06], goal: [-1.994, 0.192], via: [[0.879, -4.911], [1.758, -4.375], [2.359, -3.54], [2.587, -2.536], [2.405, -1.523], [1.843, -0.66], [0.989, -0.085], [-0.013, 0.113]], aggressive: false, speed: 0.807}
      - {start: [-2.515, -1.737], goal: [-1.993, 0.225], via: [[-2.607, -2.743], [-2.312, -3.709], [-1.674, -4.492], [-0.788, -4.976], [0.204, -5.091], [1.176, -4.818], [1.974, -4.199], [2.479, -3.325], [2.616, -2.325], [2.365, -1.346], [1.77, -0.545], [0.907, -0.019], [-0.078, 0.148]], aggressive: false, speed: 0.72}
      - {start: [2.044, -2.989], goal: [-2.013, -0.287], via: [[2.092, -2.216], [1.841, -1.451], [1.345, -0.856], [0.669, -0.477]], aggressive: false, speed: 0.722}
  - name: test_000225_straight_crossing
    group: straight
    path: {type: straight, length: 12.986}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000225]
    start_offset: [-0.156, -0.301]
    walkers:
      - {start: [1.126, 3.101], goal: [4.298, -3.437], aggressive: false, speed: 0.739}
      - {start: [4.515, -3.999], goal: [1.082, 3.08], aggressive: false, speed: 0.868}
      - {start: [0.911, 4.331], goal: [4.607, -3.287], aggressive: false, speed: 0.855}
      - {start: [0.619, 5.413], goal: [4.795, -3.196], aggressive: false, speed: 0.862}
      - {start: [-0.149, 5.707], goal: [4.289, -3.442], aggressive: false, speed: 0.738}
  - name: test_000226_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.848, 0.0], [7.696, 3.547], [3.442, 4.15], [1.641, 6.649]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000226]
    static_positions: [[3.249, -0.815], [9.581, 1.861], [4.904, 2.112], [3.744, 6.212]]
  - name: test_000227_straight_empty
    group: straight
    path: {type: straight, length: 8.091}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000227]
  - name: test_000228_straight_corridor
    group: straight
    path: {type: straight, length: 10.465}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000228]
    static_positions: [[1.3, 1.485], [1.938, -1.509], [2.677, 1.537], [3.362, -1.576], [4.147, 1.57], [4.631, -1.609], [5.251, 1.49], [6.054, -1.546], [6.652, 1.543], [7.355, -1.618], [7.999, 1.477], [8.646, -1.584]]
  - name: test_000229_circle_crowd
    group: circle
    path: {type: circle, diameter: 8.725, clockwise: false}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000229]
    crowd_center: [-3.592, 7.867]
    crowd_radius: 4.361
  - name: test_000230_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.25, 0.0], [2.645, -0.029], [3.032, -0.117], [3.402, -0.26], [3.746, -0.457], [4.057, -0.702], [4.329, -0.99], [4.556, -1.315], [4.732, -1.671], [4.853, -2.048], [4.968, -2.404], [5.134, -2.74], [5.348, -3.047], [5.605, -3.319], [5.899, -3.551], [6.224, -3.736], [6.573, -3.871], [6.938, -3.954], [7.311, -3.982], [9.4, -3.982]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000230]
    static_positions: [[3.431, -2.049], [2.227, -2.176]]
    start_offset: [-0.129, 0.494]
  - name: test_000231_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.309, clockwise: false}
    static: 4
    regular: 2
    aggressive: 0
    seeds: [30000000231]
    static_positions: [[-1.62, 3.68], [0.463, 2.509], [4.951, 4.723], [2.347, 3.325]]
    crowd_center: [-1.429, 6.552]
    crowd_radius: 4.727
    start_offset: [-0.303, -0.122]
  - name: test_000232_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.114, 0.0], [6.456, 1.737]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000232]
    start_offset: [-0.209, -0.491]
    walkers:
      - {start: [7.133, 2.211], goal: [-2.0, 0.108], via: [[3.693, 0.423], [2.847, 0.108]], aggressive: false, speed: 0.91}
      - {start: [5.329, 1.359], goal: [-2.0, 0.184], via: [[3.621, 0.471], [2.813, 0.184]], aggressive: false, speed: 0.703}
  - name: test_000233_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.157, 0.0], [2.556, -0.015], [2.954, -0.06], [3.347, -0.134], [3.733, -0.238], [4.11, -0.37], [4.477, -0.53], [4.83, -0.717], [5.169, -0.931], [5.49, -1.168], [5.793, -1.43], [6.92, -2.478], [7.196, -2.708], [7.495, -2.908], [7.814, -3.075], [8.149, -3.206], [8.496, -3.301], [8.851, -3.359], [9.21, -3.378], [11.092, -3.378]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000233]
    static_positions: [[6.157, 0.297], [4.625, -2.377], [7.067, -0.496], [5.262, -3.098], [7.65, -1.188]]
    walkers:
      - {start: [5.153, -1.267], goal: [-2.0, -0.279], via: [[4.385, -0.797], [3.56, -0.482], [2.681, -0.31]], aggressive: false, speed: 0.725}
      - {start: [10.452, -3.654], goal: [-2.0, -0.276], via: [[8.478, -3.574], [7.505, -3.225], [6.676, -2.628], [5.267, -1.349], [4.499, -0.854], [3.665, -0.509], [2.768, -0.317]], aggressive: false, speed: 0.769}
      - {start: [6.866, -2.013], goal: [-2.0, 0.304], via: [[5.441, -0.755], [4.584, -0.248], [3.668, 0.094], [2.702, 0.274]], aggressive: true, speed: 0.673}
  - name: test_000234_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.697, 0.0], [3.097, -0.018], [3.493, -0.072], [3.882, -0.163], [4.262, -0.288], [4.629, -0.447], [4.979, -0.638], [5.311, -0.861], [5.622, -1.113], [5.908, -1.392], [6.168, -1.696], [6.399, -2.022], [6.599, -2.368], [6.768, -2.73], [6.902, -3.107], [7.002, -3.494], [7.067, -3.888], [7.095, -4.287], [7.087, -4.686], [7.018, -5.748], [7.006, -6.135], [7.022, -6.521], [7.066, -6.906], [7.136, -7.286], [7.234, -7.66], [7.358, -8.027], [7.507, -8.383], [7.682, -8.729], [7.88, -9.061], [8.102, -9.378], [8.346, -9.678], [8.61, -9.96], [8.894, -10.223], [9.196, -10.465], [9.514, -10.685], [9.847, -10.882], [10.193, -11.054], [10.551, -11.202], [10.918, -11.323], [11.293, -11.419], [11.674, -11.487], [12.058, -11.528], [12.445, -11.542], [14.489, -11.542]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000234]
    static_positions: [[4.004, -3.259], [4.714, -2.427], [3.708, -2.238], [11.41, -13.59], [11.45, -12.44], [10.41, -13.107]]
    start_offset: [-0.362, -0.037]
  - name: test_000235_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.117, 0.0], [1.492, 0.016], [1.864, 0.064], [2.231, 0.144], [2.589, 0.255], [2.936, 0.396], [3.271, 0.567], [3.589, 0.765], [3.889, 0.99], [4.169, 1.24], [4.426, 1.513], [4.659, 1.807], [4.866, 2.119], [5.045, 2.449], [5.196, 2.792], [5.901, 4.609], [6.057, 4.961], [6.244, 5.297], [6.462, 5.615], [6.708, 5.911], [6.98, 6.183], [7.276, 6.429], [7.594, 6.646], [7.93, 6.833], [8.282, 6.988], [8.647, 7.111], [9.021, 7.199], [9.402, 7.252], [9.787, 7.27], [10.951, 7.27]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000235]
    start_offset: [0.152, 0.152]
    walkers:
      - {start: [5.479, 4.32], goal: [-2.0, 0.289], via: [[4.754, 2.519], [4.24, 1.746], [3.571, 1.112], [2.785, 0.647], [1.899, 0.368]], aggressive: false, speed: 0.844}
      - {start: [4.613, 4.618], goal: [-2.0, 1.204], via: [[3.934, 2.928], [3.523, 2.316], [3.005, 1.832], [2.421, 1.487], [1.716, 1.266]], aggressive: false, speed: 0.844}
      - {start: [3.803, 5.062], goal: [-2.0, 2.12], via: [[3.174, 3.447], [2.129, 2.357]], aggressive: true, speed: 0.844}
  - name: test_000236_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.52, 0.0], [5.017, 4.271]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000236]
    start_offset: [-0.299, 0.165]
  - name: test_000237_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.696, 0.0], [3.074, -0.019], [3.449, -0.075], [3.817, -0.169], [4.173, -0.298], [4.515, -0.462], [4.839, -0.659], [5.141, -0.888], [5.42, -1.145], [5.671, -1.429], [5.894, -1.736], [7.484, -4.185], [7.698, -4.473], [7.946, -4.733], [8.224, -4.96], [8.528, -5.15], [8.854, -5.302], [9.196, -5.411], [9.549, -5.478], [9.907, -5.5], [11.467, -5.5]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000237]
    start_offset: [-0.083, 0.244]
    walkers:
      - {start: [9.399, -2.472], goal: [3.272, -3.254], aggressive: true, speed: 0.957}
      - {start: [2.19, -3.308], goal: [9.389, -2.389], aggressive: false, speed: 0.854}
  - name: test_000238_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.528, 0.0], [2.926, 0.018], [3.321, 0.072], [3.709, 0.162], [4.088, 0.286], [4.453, 0.445], [4.803, 0.636], [5.134, 0.858], [5.443, 1.108], [5.729, 1.386], [5.988, 1.689], [6.218, 2.014], [6.419, 2.359], [6.707, 2.911], [6.902, 3.254], [7.121, 3.581], [7.363, 3.891], [7.627, 4.184], [7.911, 4.456], [8.215, 4.706], [8.536, 4.935], [8.873, 5.139], [9.223, 5.318], [9.586, 5.471], [9.959, 5.598], [10.34, 5.697], [10.728, 5.768], [11.119, 5.811], [11.512, 5.825], [13.667, 5.825]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000238]
    static_positions: [[8.874, 7.101], [9.76, 6.522]]
    start_offset: [0.333, 0.189]
  - name: test_000239_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.636, 0.0], [2.016, 0.013], [2.395, 0.052], [2.77, 0.117], [3.14, 0.207], [3.503, 0.323], [3.857, 0.463], [4.201, 0.627], [4.532, 0.814], [4.85, 1.023], [5.153, 1.254], [5.44, 1.504], [5.709, 1.774], [5.958, 2.062], [6.188, 2.366], [6.409, 2.643], [6.661, 2.892], [6.941, 3.109], [7.245, 3.291], [7.569, 3.435], [7.908, 3.54], [8.257, 3.603], [8.61, 3.625], [11.523, 3.625]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000239]
    walkers:
      - {start: [8.311, 3.313], goal: [-2.0, -0.289], via: [[7.486, 3.081], [6.784, 2.607], [5.499, 1.171], [4.692, 0.577], [3.793, 0.127], [2.824, -0.166], [1.834, -0.283]], aggressive: false, speed: 0.89}
      - {start: [14.423, 3.549], goal: [-2.0, -0.076], via: [[8.557, 3.545], [7.624, 3.369], [6.798, 2.901], [5.496, 1.454], [4.714, 0.843], [3.84, 0.377], [2.899, 0.07], [1.916, -0.067]], aggressive: false, speed: 0.845}
  - name: test_000240_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 8.68, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000240]
    walkers:
      - {start: [-3.404, -6.497], goal: [-2.007, -0.263], via: [[-2.822, -7.217], [-2.091, -7.786], [-1.249, -8.172], [-0.341, -8.356], [0.585, -8.328], [1.48, -8.089], [2.297, -7.652], [2.992, -7.04], [3.53, -6.286], [3.881, -5.429], [4.027, -4.514], [3.96, -3.59], [3.685, -2.706], [3.214, -1.908], [2.574, -1.238], [1.798, -0.732], [0.927, -0.417]], aggressive: true, speed: 0.953}
      - {start: [-2.604, -6.122], goal: [-2.027, -1.138], via: [[-2.135, -6.663], [-1.557, -7.085], [-0.846, -7.38], [-0.139, -7.492], [0.575, -7.442], [1.26, -7.233], [1.879, -6.874], [2.402, -6.385], [2.801, -5.791], [3.056, -5.123], [3.154, -4.414], [3.089, -3.701], [2.866, -3.021], [2.495, -2.409], [1.996, -1.897], [1.394, -1.51], [0.72, -1.268]], aggressive: false, speed: 0.953}
      - {start: [-1.923, -5.566], goal: [-2.047, -2.013], via: [[-1.254, -6.243], [-0.274, -6.605], [0.674, -6.517], [1.506, -6.053], [2.244, -4.741], [2.188, -3.698], [1.734, -2.861], [0.893, -2.242]], aggressive: false, speed: 0.953}
  - name: test_000241_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.342, clockwise: true}
    static: 4
    regular: 2
    aggressive: 2
    seeds: [30000000241]
    static_positions: [[0.523, -2.044], [1.574, -2.113], [-2.364, -0.202], [-2.277, 0.838]]
    crowd_center: [2.247, -3.722]
    crowd_radius: 3.668
    walkers:
      - {start: [0.548, -4.212], goal: [1.501, 0.013], via: [[-0.404, -4.246], [-1.275, -3.858], [-1.888, -3.122], [-2.114, -2.196], [-1.909, -1.265], [-1.317, -0.519], [-0.458, -0.109]], aggressive: true, speed: 0.578}
  - name: test_000242_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.133, 0.0], [5.669, 3.094], [1.955, 7.523], [2.937, 9.932]]}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000242]
    crowd_center: [4.163, 1.947]
    crowd_radius: 4.734
  - name: test_000243_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.918, 0.0], [8.474, 3.714], [8.879, 7.773], [14.227, 6.467]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000243]
    static_positions: [[5.698, 3.199], [7.86, 1.424], [7.269, 5.662], [10.087, 5.839], [11.148, 8.651], [10.883, 5.815]]
    walkers:
      - {start: [12.48, 7.039], goal: [-1.5, 0.141], via: [[9.57, 7.75], [8.7, 7.404], [8.403, 4.423], [8.151, 3.633], [4.282, 0.478], [3.493, 0.141]], aggressive: false, speed: 0.772}
  - name: test_000244_straight_crossing
    group: straight
    path: {type: straight, length: 6.924}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000244]
    walkers:
      - {start: [3.591, 3.484], goal: [6.615, -3.658], aggressive: false, speed: 0.907}
      - {start: [7.198, -4.375], goal: [3.827, 3.584], aggressive: true, speed: 0.873}
      - {start: [2.979, 5.155], goal: [6.697, -3.623], aggressive: true, speed: 0.953}
  - name: test_000245_circle_head_on
    group: circle
    path: {type: circle, diameter: 6.853, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000245]
    walkers:
      - {start: [3.477, 2.151], goal: [-1.991, -0.336], via: [[3.04, 1.313], [2.406, 0.611], [1.6, 0.087], [0.703, -0.209]], aggressive: true, speed: 0.899}
      - {start: [3.784, 3.097], goal: [-1.988, -0.431], via: [[3.578, 2.15], [3.125, 1.268], [2.477, 0.547], [1.648, 0.004], [0.728, -0.301]], aggressive: false, speed: 0.639}
  - name: test_000246_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.868, 0.0], [3.26, 0.03], [3.643, 0.118], [4.008, 0.262], [4.347, 0.46], [4.653, 0.706], [4.919, 0.996], [5.138, 1.322], [5.305, 1.678], [6.36, 4.434], [6.507, 4.781], [6.681, 5.115], [6.879, 5.436], [7.1, 5.74], [7.344, 6.028], [7.609, 6.295], [7.894, 6.543], [8.196, 6.768], [8.514, 6.97], [8.847, 7.147], [9.191, 7.299], [9.547, 7.424], [9.911, 7.522], [10.281, 7.593], [10.655, 7.635], [11.032, 7.649], [13.186, 7.649]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000246]
    walkers:
      - {start: [3.425, 4.521], goal: [5.61, -3.581], aggressive: true, speed: 0.785}
      - {start: [2.354, 5.108], goal: [4.759, -3.811], aggressive: false, speed: 0.767}
      - {start: [2.766, 6.094], goal: [5.391, -3.64], aggressive: false, speed: 0.775}
      - {start: [6.054, -6.087], goal: [3.208, 4.463], aggressive: false, speed: 0.936}
      - {start: [1.788, 7.581], goal: [4.853, -3.785], aggressive: false, speed: 0.985}
      - {start: [2.524, 8.655], goal: [5.809, -3.527], aggressive: false, speed: 0.707}
      - {start: [1.473, 9.246], goal: [4.978, -3.752], aggressive: true, speed: 0.72}
  - name: test_000247_straight_crowd
    group: straight
    path: {type: straight, length: 12.102}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000247]
    crowd_center: [8.301, -0.652]
    crowd_radius: 4.662
  - name: test_000248_circle_head_on
    group: circle
    path: {type: circle, diameter: 5.64, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000248]
    start_offset: [0.384, -0.142]
    walkers:
      - {start: [-2.148, -5.099], goal: [-1.988, 0.383], via: [[-1.224, -5.703], [-0.149, -5.948], [0.945, -5.806], [1.922, -5.293], [2.66, -4.474], [3.069, -3.449], [3.096, -2.346], [2.74, -1.302], [2.044, -0.446], [1.094, 0.116], [0.008, 0.313]], aggressive: true, speed: 0.733}
      - {start: [2.457, -4.396], goal: [-1.995, 0.171], via: [[2.827, -3.55], [2.913, -2.636], [2.71, -1.735], [2.239, -0.948], [1.542, -0.341], [0.696, 0.014]], aggressive: false, speed: 0.963}
      - {start: [2.456, -2.689], goal: [-2.011, -0.288], via: [[2.298, -1.939], [1.897, -1.256], [1.324, -0.746], [0.596, -0.434]], aggressive: false, speed: 0.743}
  - name: test_000249_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.702, 0.0], [8.598, 4.492], [11.063, 5.274]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000249]
    start_offset: [-0.082, 0.305]
  - name: test_000250_straight_mixed
    group: straight
    path: {type: straight, length: 9.979}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000250]
    crowd_center: [3.362, -0.871]
    crowd_radius: 3.682
    start_offset: [0.27, -0.369]
    walkers:
      - {start: [14.533, -0.177], goal: [-2.0, -0.177], aggressive: true, speed: 0.899}
      - {start: [7.259, 0.364], goal: [-2.0, 0.364], aggressive: false, speed: 0.632}
      - {start: [11.967, 0.168], goal: [-2.0, 0.168], aggressive: false, speed: 0.841}
  - name: test_000251_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.957, 0.0], [3.351, 0.014], [3.743, 0.058], [4.131, 0.13], [4.512, 0.23], [4.886, 0.358], [5.248, 0.513], [5.599, 0.694], [5.935, 0.9], [6.255, 1.131], [6.558, 1.384], [6.841, 1.659], [7.103, 1.954], [7.342, 2.267], [7.559, 2.597], [7.75, 2.942], [7.916, 3.3], [8.054, 3.669], [8.166, 4.048], [8.249, 4.433], [8.304, 4.824], [8.423, 5.974], [8.475, 6.357], [8.553, 6.735], [8.656, 7.108], [8.784, 7.473], [8.935, 7.828], [9.11, 8.173], [9.308, 8.505], [9.527, 8.824], [9.767, 9.126], [10.027, 9.413], [10.305, 9.681], [10.601, 9.93], [10.912, 10.159], [11.238, 10.367], [11.577, 10.552], [11.928, 10.715], [12.289, 10.854], [12.658, 10.968], [13.034, 11.057], [13.415, 11.121], [13.8, 11.16], [14.186, 11.173], [17.183, 11.173]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000251]
    walkers:
      - {start: [18.173, 11.347], goal: [-2.0, 0.174], via: [[14.246, 11.346], [13.243, 11.268], [12.269, 11.03], [11.34, 10.621], [10.5, 10.069], [9.76, 9.377], [9.15, 8.574], [8.683, 7.68], [8.373, 6.716], [8.119, 4.759], [7.92, 3.83], [7.559, 2.956], [7.039, 2.156], [6.387, 1.469], [5.62, 0.911], [4.767, 0.503], [3.85, 0.255]], aggressive: false, speed: 0.744}
      - {start: [21.582, 10.971], goal: [-2.0, -0.202], via: [[13.631, 10.94], [12.689, 10.764], [11.785, 10.426], [10.961, 9.944], [10.225, 9.321], [9.609, 8.586], [9.127, 7.756], [8.795, 6.851], [8.332, 3.898], [7.968, 2.935], [7.431, 2.051], [6.742, 1.283], [5.922, 0.655], [4.999, 0.188], [4.01, -0.098]], aggressive: false, speed: 0.837}
  - name: test_000252_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.92, 0.0], [2.305, 0.022], [2.686, 0.087], [3.057, 0.194], [3.413, 0.343], [3.751, 0.53], [4.065, 0.755], [4.352, 1.013], [6.028, 2.703], [6.3, 2.958], [6.589, 3.193], [6.894, 3.406], [7.214, 3.597], [7.546, 3.764], [7.89, 3.908], [8.243, 4.026], [8.603, 4.118], [8.97, 4.185], [9.34, 4.225], [9.712, 4.238], [12.303, 4.238]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000252]
    static_positions: [[7.972, 4.085], [7.125, 3.597], [2.654, 0.094], [3.174, 1.807], [5.636, 4.376]]
    start_offset: [0.019, -0.445]
  - name: test_000253_straight_corridor
    group: straight
    path: {type: straight, length: 11.326}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000253]
    static_positions: [[4.689, 1.514], [5.196, -1.44], [5.919, 1.427], [6.73, -1.473], [7.259, 1.522], [8.521, 1.457]]
    start_offset: [-0.409, -0.14]
  - name: test_000254_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.728, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000254]
    walkers:
      - {start: [2.551, -5.041], goal: [-2.008, -0.251], via: [[2.908, -4.292], [3.052, -3.456], [2.963, -2.632], [2.657, -1.861], [2.141, -1.188], [1.476, -0.692], [0.702, -0.393]], aggressive: false, speed: 0.733}
      - {start: [-3.342, -1.973], goal: [-1.992, 0.316], via: [[-3.598, -2.972], [-3.563, -4.002], [-3.238, -4.981], [-2.652, -5.829], [-1.862, -6.468], [-0.912, -6.867], [0.113, -6.982], [1.128, -6.803], [2.052, -6.346], [2.801, -5.658], [3.333, -4.776], [3.596, -3.779], [3.567, -2.748], [3.249, -1.767], [2.678, -0.927], [1.882, -0.272], [0.933, 0.133]], aggressive: false, speed: 0.86}
      - {start: [-6.466, -0.993], goal: [0.152, -3.478], aggressive: false, speed: 0.878}
      - {start: [0.839, -3.841], goal: [-6.501, -1.085], aggressive: false, speed: 0.712}
      - {start: [-7.871, -0.349], goal: [0.19, -3.376], aggressive: true, speed: 0.811}
      - {start: [2.476, -3.863], goal: [-6.306, -0.565], aggressive: true, speed: 0.714}
  - name: test_000255_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.109, 0.0], [1.5, -0.022], [1.886, -0.089], [2.262, -0.199], [2.623, -0.351], [2.965, -0.542], [3.282, -0.772], [3.572, -1.036], [3.829, -1.331], [4.052, -1.653], [4.236, -1.999], [4.38, -2.363], [5.043, -4.366], [5.175, -4.711], [5.341, -5.042], [5.537, -5.355], [5.763, -5.648], [6.016, -5.918], [6.293, -6.162], [6.593, -6.379], [6.912, -6.565], [7.247, -6.72], [7.596, -6.843], [7.955, -6.931], [8.321, -6.984], [8.69, -7.002], [10.491, -7.002]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000255]
    static_positions: [[7.335, -6.657], [9.071, -5.041], [4.075, -4.092]]
  - name: test_000256_circle_standing
    group: circle
    path: {type: circle, diameter: 4.956, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000256]
    static_positions: [[-0.637, 3.208], [2.554, 2.071]]
    start_offset: [0.068, -0.265]
  - name: test_000257_circle_standing
    group: circle
    path: {type: circle, diameter: 9.698, clockwise: false}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000257]
    static_positions: [[3.05, 6.524], [-0.911, 9.492], [4.34, 9.352], [-2.821, 3.994]]
    start_offset: [0.156, -0.396]
  - name: test_000258_straight_corridor
    group: straight
    path: {type: straight, length: 10.353}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000258]
    static_positions: [[3.585, 1.401], [4.045, -1.432], [4.503, 1.44], [4.908, -1.491], [5.471, 1.431], [5.88, -1.51], [6.375, 1.443]]
    start_offset: [0.066, 0.499]
  - name: test_000259_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.402, 0.0], [2.784, -0.013], [3.164, -0.052], [3.541, -0.117], [3.913, -0.207], [4.277, -0.323], [4.633, -0.463], [4.978, -0.627], [5.311, -0.815], [5.631, -1.024], [5.936, -1.255], [6.224, -1.506], [6.495, -1.776], [8.185, -3.584], [8.456, -3.855], [8.745, -4.106], [9.05, -4.337], [9.37, -4.547], [9.704, -4.735], [10.05, -4.899], [10.406, -5.039], [10.771, -5.155], [11.143, -5.246], [11.52, -5.311], [11.901, -5.35], [12.284, -5.363], [14.805, -5.363]]}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [30000000259]
    static_positions: [[5.0, -4.749], [5.902, -4.3], [5.532, -3.41], [4.565, -3.659], [13.348, -3.679], [13.979, -2.902], [13.292, -2.131], [12.543, -2.949], [6.094, 1.978], [5.728, 1.058]]
  - name: test_000260_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.507, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000260]
    start_offset: [0.487, -0.156]
    walkers:
      - {start: [3.255, 2.161], goal: [1.494, -0.227], via: [[3.433, 3.191], [3.293, 4.227], [2.848, 5.172], [2.139, 5.94], [1.231, 6.46], [0.221, 6.681], [-0.821, 6.588], [-1.786, 6.187], [-2.585, 5.513], [-3.145, 4.631], [-3.414, 3.621], [-3.366, 2.577], [-3.006, 1.595], [-2.368, 0.768], [-1.511, 0.171], [-0.513, -0.141]], aggressive: false, speed: 0.609}
      - {start: [2.916, 4.47], goal: [1.502, 0.047], via: [[2.429, 5.273], [1.728, 5.898], [0.874, 6.289], [-0.057, 6.412], [-0.983, 6.256], [-1.828, 5.832], [-2.504, 5.18], [-2.959, 4.358], [-3.153, 3.439], [-3.069, 2.504], [-2.713, 1.635], [-2.118, 0.908], [-1.329, 0.387], [-0.428, 0.123]], aggressive: false, speed: 0.387}
      - {start: [1.466, 1.094], goal: [-6.817, 6.064], aggressive: false, speed: 0.81}
      - {start: [-7.801, 6.487], goal: [0.535, 1.486], aggressive: false, speed: 0.974}
  - name: test_000261_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.214, clockwise: true}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000261]
    static_positions: [[3.454, -0.252], [1.473, -2.4], [4.409, -2.153], [4.467, -3.943], [1.588, -3.751], [3.783, -5.565], [2.402, -6.951], [0.616, -4.652]]
    walkers:
      - {start: [3.347, -2.838], goal: [1.491, 0.3], via: [[3.269, -3.876], [2.885, -4.826], [2.22, -5.626], [1.342, -6.185], [0.335, -6.448], [-0.704, -6.39], [-1.676, -6.018], [-2.476, -5.377], [-3.051, -4.51], [-3.334, -3.508], [-3.296, -2.468], [-2.943, -1.49], [-2.307, -0.666], [-1.449, -0.077], [-0.467, 0.219]], aggressive: true, speed: 0.384}
      - {start: [2.336, -0.963], goal: [1.497, 0.112], via: [[2.881, -1.786], [3.148, -2.736], [3.109, -3.722], [2.769, -4.649], [2.161, -5.426], [1.343, -5.978], [0.395, -6.253], [-0.588, -6.222], [-1.517, -5.89], [-2.299, -5.288], [-2.859, -4.475], [-3.141, -3.529], [-3.119, -2.543], [-2.794, -1.611], [-2.199, -0.823], [-1.394, -0.26], [-0.45, 0.03]], aggressive: false, speed: 0.514}
      - {start: [-2.136, -4.94], goal: [-2.008, -0.226], via: [[-1.478, -5.503], [-0.68, -5.839], [0.182, -5.917], [1.044, -5.722], [1.789, -5.281], [2.365, -4.634], [2.717, -3.843], [2.813, -2.983], [2.643, -2.134], [2.21, -1.363], [1.576, -0.774], [0.792, -0.406]], aggressive: false, speed: 0.768}
  - name: test_000262_straight_crossing
    group: straight
    path: {type: straight, length: 10.339}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000262]
    start_offset: [0.198, -0.11]
    walkers:
      - {start: [7.349, 4.453], goal: [11.02, -4.0], aggressive: false, speed: 0.847}
      - {start: [11.133, -4.865], goal: [7.128, 4.357], aggressive: true, speed: 0.865}
      - {start: [5.851, 5.632], goal: [10.19, -4.36], aggressive: true, speed: 0.821}
      - {start: [10.959, -6.77], goal: [6.286, 3.991], aggressive: false, speed: 0.863}
      - {start: [5.366, 7.25], goal: [10.374, -4.281], aggressive: true, speed: 0.977}
      - {start: [12.162, -8.076], goal: [6.82, 4.224], aggressive: false, speed: 0.844}
      - {start: [4.686, 8.784], goal: [10.362, -4.285], aggressive: false, speed: 0.957}
  - name: test_000263_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.908, 0.0], [6.684, 5.852]]}
    static: 3
    regular: 3
    aggressive: 1
    seeds: [30000000263]
    static_positions: [[8.816, 3.636], [6.295, 2.47], [8.257, 1.92]]
    crowd_center: [3.637, -0.152]
    crowd_radius: 4.099
    start_offset: [0.396, -0.27]
    walkers:
      - {start: [4.136, -0.164], goal: [-2.0, -0.164], aggressive: false, speed: 0.745}
      - {start: [5.402, 0.078], goal: [-2.0, 0.078], aggressive: true, speed: 0.909}
      - {start: [5.78, 1.396], goal: [-2.0, 0.311], via: [[5.658, 0.481]], aggressive: true, speed: 0.788}
  - name: test_000264_straight_crossing
    group: straight
    path: {type: straight, length: 7.598}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000264]
    walkers:
      - {start: [0.189, 4.163], goal: [4.529, -4.327], aggressive: false, speed: 0.945}
      - {start: [0.172, 5.01], goal: [4.858, -4.159], aggressive: true, speed: 0.996}
      - {start: [-0.505, 6.081], goal: [4.756, -4.211], aggressive: true, speed: 0.714}
      - {start: [5.939, -6.174], goal: [0.559, 4.352], aggressive: false, speed: 0.869}
      - {start: [-1.255, 6.848], goal: [4.473, -4.356], aggressive: false, speed: 0.964}
  - name: test_000265_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.67, clockwise: true}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000265]
    static_positions: [[-0.618, -4.446], [0.56, -4.353], [5.155, -2.266], [6.065, -1.706]]
    start_offset: [0.122, 0.455]
    walkers:
      - {start: [3.605, -3.74], goal: [-1.99, 0.353], via: [[3.572, -2.706], [3.249, -1.723], [2.662, -0.871], [1.874, -0.228], [0.92, 0.173]], aggressive: false, speed: 0.752}
      - {start: [2.475, -1.564], goal: [1.508, -0.246], via: [[2.875, -2.341], [3.039, -3.2], [2.952, -4.069], [2.622, -4.879], [2.075, -5.561], [1.341, -6.067], [0.509, -6.335], [-0.365, -6.355], [-1.209, -6.127], [-1.953, -5.668], [-2.537, -5.017], [-2.915, -4.209], [-3.042, -3.345], [-2.919, -2.479], [-2.556, -1.684], [-1.981, -1.026], [-1.243, -0.557], [-0.384, -0.316]], aggressive: false, speed: 0.68}
      - {start: [3.219, -4.54], goal: [1.496, 0.148], via: [[2.758, -5.387], [2.075, -6.075], [1.227, -6.545], [0.281, -6.761], [-0.681, -6.704], [-1.595, -6.379], [-2.382, -5.813], [-2.98, -5.049], [-3.338, -4.154], [-3.433, -3.189], [-3.257, -2.236], [-2.824, -1.375], [-2.163, -0.665], [-1.331, -0.167], [-0.393, 0.08]], aggressive: false, speed: 0.535}
  - name: test_000266_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.682, 0.0], [4.293, 3.751]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000266]
    start_offset: [0.293, 0.008]
    walkers:
      - {start: [3.997, 3.063], goal: [2.29, -3.363], aggressive: false, speed: 0.926}
      - {start: [3.264, 4.286], goal: [1.302, -3.1], aggressive: true, speed: 0.807}
      - {start: [3.416, 5.274], goal: [1.198, -3.072], aggressive: false, speed: 0.736}
  - name: test_000267_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.292, 0.0], [7.866, -4.531], [5.386, -7.149], [1.925, -7.466]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000267]
    static_positions: [[8.81, -1.372], [7.667, -1.089], [3.999, -4.191], [4.863, -3.518], [3.881, -2.988]]
    walkers:
      - {start: [1.167, -7.208], goal: [-2.0, -0.326], via: [[5.112, -6.846], [7.031, -4.938], [4.444, -0.719], [3.941, -0.326]], aggressive: false, speed: 0.888}
  - name: test_000268_straight_groups
    group: straight
    path: {type: straight, length: 9.742}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000268]
    static_positions: [[7.332, -1.413], [6.459, -1.005], [6.097, -1.932], [6.996, -2.364]]
  - name: test_000269_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.839, 0.0], [2.213, 0.015], [2.585, 0.062], [2.951, 0.139], [3.309, 0.246], [3.658, 0.382], [3.994, 0.546], [4.315, 0.738], [4.619, 0.955], [4.905, 1.197], [5.169, 1.462], [5.411, 1.748], [5.628, 2.053], [5.819, 2.374], [5.983, 2.711], [6.118, 3.059], [7.077, 5.864], [7.22, 6.215], [7.401, 6.547], [7.618, 6.857], [7.869, 7.141], [8.15, 7.394], [8.458, 7.614], [8.789, 7.799], [9.139, 7.944], [9.502, 8.05], [9.876, 8.114], [10.254, 8.135], [11.936, 8.135]]}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [30000000269]
    static_positions: [[4.212, 2.78], [7.05, 1.389], [7.653, 2.544], [4.824, 4.174], [7.95, 3.61], [5.116, 4.942], [8.273, 4.52], [5.502, 5.986], [4.054, 1.682], [3.003, 1.484]]
    start_offset: [-0.365, -0.166]
    walkers:
      - {start: [5.869, 2.634], goal: [-2.0, 0.069], via: [[5.36, 1.8], [4.679, 1.096], [3.863, 0.559], [2.949, 0.212], [1.979, 0.075]], aggressive: false, speed: 0.849}
      - {start: [8.134, 7.442], goal: [-2.0, 0.053], via: [[7.471, 6.739], [7.029, 5.883], [6.1, 3.171], [5.718, 2.308], [5.167, 1.542], [4.469, 0.913], [3.653, 0.442], [2.756, 0.152]], aggressive: false, speed: 0.743}
  - name: test_000270_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.757, 0.0], [2.142, 0.028], [2.519, 0.112], [2.88, 0.249], [3.218, 0.437], [3.524, 0.672], [3.794, 0.949], [4.252, 1.495], [4.524, 1.781], [4.83, 2.03], [5.163, 2.24], [5.521, 2.406], [5.896, 2.527], [6.283, 2.6], [6.677, 2.625], [9.65, 2.625]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000270]
    static_positions: [[2.536, 2.527], [2.035, 1.467]]
  - name: test_000271_straight_head_on
    group: straight
    path: {type: straight, length: 5.495}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000271]
    start_offset: [-0.308, 0.257]
    walkers:
      - {start: [7.727, -0.085], goal: [-2.0, -0.085], aggressive: false, speed: 0.731}
  - name: test_000272_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.015, 0.0], [1.387, 0.014], [1.756, 0.058], [2.121, 0.13], [2.479, 0.23], [2.828, 0.358], [3.167, 0.512], [3.492, 0.693], [3.802, 0.898], [4.095, 1.127], [4.37, 1.378], [4.624, 1.649], [4.856, 1.94], [5.065, 2.247], [5.279, 2.56], [5.519, 2.854], [5.782, 3.126], [6.068, 3.376], [6.373, 3.6], [6.697, 3.798], [7.036, 3.968], [7.388, 4.108], [7.75, 4.219], [8.121, 4.298], [8.497, 4.346], [8.876, 4.362], [9.911, 4.362]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000272]
    start_offset: [0.076, 0.023]
    walkers:
      - {start: [7.565, 3.875], goal: [-2.0, -0.274], via: [[6.713, 3.487], [5.973, 2.928], [4.74, 1.372], [3.95, 0.668], [3.038, 0.152], [2.036, -0.166], [0.992, -0.274]], aggressive: false, speed: 0.836}
      - {start: [7.871, 2.941], goal: [-2.0, -1.257], via: [[7.286, 2.682], [6.747, 2.299], [6.279, 1.793], [5.75, 1.044], [4.984, 0.236], [4.001, -0.463], [2.94, -0.939], [1.833, -1.198]], aggressive: false, speed: 0.836}
  - name: test_000273_circle_along
    group: circle
    path: {type: circle, diameter: 9.654, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000273]
    start_offset: [-0.306, 0.24]
    walkers:
      - {start: [4.601, -3.159], goal: [1.498, 0.099], via: [[4.846, -4.138], [4.884, -5.147], [4.715, -6.142], [4.345, -7.081], [3.79, -7.924], [3.074, -8.635], [2.228, -9.185], [1.287, -9.549], [0.291, -9.713], [-0.718, -9.669], [-1.696, -9.418], [-2.601, -8.973], [-3.396, -8.351], [-4.047, -7.58], [-4.525, -6.691], [-4.812, -5.723], [-4.893, -4.717], [-4.767, -3.716], [-4.437, -2.762], [-3.92, -1.896], [-3.235, -1.154], [-2.413, -0.569], [-1.488, -0.164], [-0.5, 0.042]], aggressive: false, speed: 0.393}
      - {start: [3.464, -1.679], goal: [1.503, -0.114], via: [[4.034, -2.453], [4.434, -3.327], [4.647, -4.264], [4.664, -5.225], [4.485, -6.169], [4.116, -7.057], [3.574, -7.851], [2.876, -8.521], [2.061, -9.03], [1.159, -9.363], [0.208, -9.504], [-0.751, -9.447], [-1.679, -9.197], [-2.536, -8.761], [-3.286, -8.16], [-3.898, -7.419], [-4.345, -6.568], [-4.609, -5.644], [-4.679, -4.685], [-4.551, -3.733], [-4.231, -2.826], [-3.734, -2.004], [-3.078, -1.301], [-2.293, -0.747], [-1.411, -0.364], [-0.47, -0.17]], aggressive: true, speed: 0.563}
      - {start: [4.219, -1.968], goal: [1.494, 0.302], via: [[4.705, -2.867], [5.002, -3.846], [5.097, -4.864], [4.987, -5.881], [4.681, -6.845], [4.183, -7.739], [3.518, -8.515], [2.711, -9.143], [1.794, -9.598], [0.806, -9.86], [-0.204, -9.921], [-1.217, -9.777], [-2.18, -9.434], [-3.056, -8.906], [-3.809, -8.214], [-4.408, -7.386], [-4.831, -6.454], [-5.057, -5.468], [-5.083, -4.446], [-4.904, -3.439], [-4.528, -2.488], [-3.97, -1.631], [-3.252, -0.902], [-2.403, -0.332], [-1.468, 0.054], [-0.464, 0.249]], aggressive: false, speed: 0.518}
  - name: test_000274_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.955, 0.0], [3.349, -0.016], [3.739, -0.066], [4.124, -0.147], [4.501, -0.261], [4.867, -0.406], [5.22, -0.58], [5.557, -0.784], [5.876, -1.015], [6.174, -1.272], [6.45, -1.553], [6.701, -1.856], [6.927, -2.179], [7.124, -2.519], [7.324, -2.864], [7.552, -3.191], [7.807, -3.498], [8.086, -3.782], [8.388, -4.042], [8.711, -4.276], [9.052, -4.482], [9.409, -4.659], [9.78, -4.806], [10.162, -4.921], [10.551, -5.004], [10.947, -5.054], [11.345, -5.07], [14.072, -5.07]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000274]
    start_offset: [0.456, -0.198]
    walkers:
      - {start: [14.689, -5.286], goal: [-2.0, -0.216], via: [[10.749, -5.247], [9.756, -5.022], [8.823, -4.596], [8.002, -3.992], [7.316, -3.231], [6.231, -1.639], [5.527, -1.029], [4.714, -0.579], [3.822, -0.304]], aggressive: false, speed: 0.95}
      - {start: [15.631, -5.381], goal: [-2.0, -0.311], via: [[10.709, -5.338], [9.701, -5.104], [8.753, -4.665], [7.921, -4.048], [7.226, -3.268], [6.159, -1.7], [5.459, -1.097], [4.664, -0.661], [3.791, -0.395]], aggressive: false, speed: 0.677}
      - {start: [12.485, -4.742], goal: [-2.0, 0.328], via: [[10.61, -4.677], [9.753, -4.442], [8.951, -4.036], [8.254, -3.484], [7.671, -2.788], [7.183, -1.977], [6.535, -1.171], [5.738, -0.515], [4.827, -0.037], [3.83, 0.249]], aggressive: true, speed: 0.89}
  - name: test_000275_straight_crowd
    group: straight
    path: {type: straight, length: 9.882}
    static: 0
    regular: 1
    aggressive: 1
    seeds: [30000000275]
    crowd_center: [4.442, -0.523]
    crowd_radius: 3.714
  - name: test_000276_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.519, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000276]
    static_positions: [[-3.313, 6.273], [-4.185, 7.056]]
    walkers:
      - {start: [-2.594, 4.772], goal: [-2.007, 0.195], via: [[-2.022, 5.48], [-1.278, 5.976], [-0.42, 6.231], [0.474, 6.223], [1.326, 5.952], [2.06, 5.442], [2.612, 4.738], [2.933, 3.903], [2.991, 2.995], [2.779, 2.126], [2.322, 1.357], [1.658, 0.758], [0.848, 0.38], [-0.054, 0.255]], aggressive: true, speed: 0.857}
      - {start: [-1.764, 4.278], goal: [-2.037, 1.16], via: [[-0.834, 5.119], [0.339, 5.267], [1.396, 4.742], [1.986, 3.717], [2.027, 3.047], [1.566, 1.958], [0.58, 1.308]], aggressive: true, speed: 0.857}
  - name: test_000277_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.716, 0.0], [7.529, 2.002]]}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000277]
    static_positions: [[1.962, 1.592], [2.742, -1.511], [3.434, 1.572], [4.123, -1.573], [4.309, 1.609], [6.173, -0.881], [7.148, -0.184], [6.294, 1.044], [4.063, 2.484], [2.98, -2.281], [4.705, 3.01], [7.333, -1.002]]
  - name: test_000278_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.217, 0.0], [2.584, -0.02], [2.946, -0.081], [3.3, -0.181], [3.641, -0.319], [3.964, -0.494], [4.266, -0.704], [4.543, -0.946], [4.792, -1.216], [5.009, -1.513], [5.193, -1.831], [6.281, -3.985], [6.471, -4.321], [6.691, -4.639], [6.938, -4.935], [7.212, -5.206], [7.51, -5.452], [7.829, -5.669], [8.167, -5.856], [8.521, -6.011], [8.887, -6.133], [9.263, -6.221], [9.645, -6.274], [10.03, -6.292], [12.261, -6.292]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000278]
    static_positions: [[7.12, -2.462], [4.8, -4.169], [7.613, -3.354], [5.197, -5.119], [6.017, -5.962], [8.356, -4.249], [7.007, -6.824]]
    walkers:
      - {start: [10.681, -6.083], goal: [-2.0, 0.209], via: [[9.717, -6.068], [8.818, -5.889], [7.971, -5.507], [7.247, -4.946], [6.665, -4.228], [5.325, -1.641], [4.717, -0.826], [3.88, -0.21], [2.906, 0.136]], aggressive: false, speed: 0.701}
  - name: test_000279_circle_groups
    group: circle
    path: {type: circle, diameter: 8.041, clockwise: true}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000279]
    static_positions: [[-2.223, -5.15], [-1.339, -5.513], [-0.867, -4.607], [-1.762, -4.081]]
    start_offset: [-0.15, -0.102]
  - name: test_000280_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.591, 0.0], [2.957, 0.019], [3.319, 0.074], [3.673, 0.165], [4.017, 0.292], [4.345, 0.453], [4.656, 0.646], [4.946, 0.87], [5.212, 1.122], [6.051, 2.001], [6.323, 2.262], [6.617, 2.497], [6.931, 2.704], [7.263, 2.883], [7.609, 3.031], [7.967, 3.148], [8.334, 3.232], [8.707, 3.282], [9.083, 3.299], [11.252, 3.299]]}
    static: 4
    regular: 2
    aggressive: 3
    seeds: [30000000280]
    static_positions: [[5.099, 1.089], [3.183, -0.694], [6.13, 4.551], [2.044, -0.006]]
    crowd_center: [5.988, 1.006]
    crowd_radius: 4.547
    start_offset: [-0.304, -0.179]
    walkers:
      - {start: [5.523, 1.824], goal: [12.752, 3.559], via: [[6.209, 2.502], [7.041, 3.059], [7.986, 3.419], [8.97, 3.554]], aggressive: false, speed: 0.539}
  - name: test_000281_straight_corridor
    group: straight
    path: {type: straight, length: 13.238}
    static: 15
    regular: 0
    aggressive: 0
    seeds: [30000000281]
    static_positions: [[3.815, 1.379], [4.214, -1.368], [4.615, 1.427], [5.438, 1.38], [5.821, -1.408], [6.269, 1.36], [6.705, -1.46], [7.163, 1.447], [7.928, 1.467], [8.464, -1.364], [8.749, 1.397], [9.29, -1.384], [10.07, -1.509], [10.488, 1.498], [10.933, -1.466]]
    walkers:
      - {start: [12.216, -0.083], goal: [-1.5, -0.083], aggressive: false, speed: 0.687}
  - name: test_000282_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.893, 0.0], [5.032, 2.955], [8.95, 5.598], [6.494, 8.755]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000282]
    static_positions: [[4.807, 2.295], [6.222, 4.757], [6.57, 1.572], [2.611, 2.013], [6.74, 4.16], [7.826, 2.014]]
  - name: test_000283_circle_head_on
    group: circle
    path: {type: circle, diameter: 6.378, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000283]
    walkers:
      - {start: [-2.864, 3.616], goal: [-2.008, 0.229], via: [[-2.604, 4.455], [-2.106, 5.178], [-1.397, 5.727], [-0.571, 6.028], [0.306, 6.068], [1.155, 5.844], [1.898, 5.376], [2.466, 4.707], [2.808, 3.898], [2.891, 3.005], [2.702, 2.147], [2.265, 1.385], [1.62, 0.789], [0.826, 0.414]], aggressive: true, speed: 0.689}
      - {start: [-1.374, 5.727], goal: [-2.008, 0.239], via: [[-0.534, 6.026], [0.338, 6.055], [1.179, 5.823], [1.912, 5.35], [2.471, 4.68], [2.804, 3.874], [2.881, 3.005], [2.687, 2.135], [2.249, 1.38], [1.605, 0.791], [0.815, 0.421]], aggressive: false, speed: 0.852}
      - {start: [1.833, 6.225], goal: [-1.988, -0.421], via: [[2.637, 5.56], [3.205, 4.711], [3.508, 3.712], [3.508, 2.669], [3.215, 1.69], [2.639, 0.82], [1.836, 0.155], [0.896, -0.244]], aggressive: true, speed: 0.989}
  - name: test_000284_circle_head_on
    group: circle
    path: {type: circle, diameter: 7.547, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000284]
    walkers:
      - {start: [3.636, -2.999], goal: [-2.001, -0.002], via: [[3.353, -2.168], [2.885, -1.429], [2.255, -0.818], [1.501, -0.372], [0.662, -0.116]], aggressive: true, speed: 0.974}
      - {start: [-2.844, -6.111], goal: [-2.002, -0.038], via: [[-2.169, -6.748], [-1.356, -7.196], [-0.457, -7.427], [0.476, -7.425], [1.374, -7.189], [2.184, -6.737], [2.856, -6.096], [3.347, -5.309], [3.625, -4.418], [3.67, -3.491], [3.483, -2.582], [3.075, -1.749], [2.471, -1.044], [1.706, -0.511], [0.835, -0.188]], aggressive: false, speed: 0.677}
      - {start: [2.108, -7.202], goal: [-1.993, 0.304], via: [[2.919, -6.544], [3.533, -5.7], [3.909, -4.726], [4.023, -3.689], [3.865, -2.657], [3.448, -1.7], [2.799, -0.883], [1.961, -0.26], [0.991, 0.126]], aggressive: false, speed: 0.646}
  - name: test_000285_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.303, 0.0], [2.698, 0.023], [3.089, 0.091], [3.468, 0.204], [3.833, 0.359], [4.177, 0.555], [4.496, 0.79], [4.786, 1.06], [5.043, 1.361], [5.264, 1.69], [5.445, 2.043], [5.585, 2.413], [6.376, 4.943], [6.503, 5.297], [6.66, 5.639], [6.845, 5.966], [7.057, 6.277], [7.294, 6.569], [7.555, 6.839], [7.838, 7.087], [8.142, 7.31], [8.462, 7.506], [8.799, 7.675], [9.148, 7.815], [9.508, 7.924], [9.876, 8.003], [10.249, 8.051], [10.625, 8.067], [12.805, 8.067]]}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000285]
    crowd_center: [7.527, 5.137]
    crowd_radius: 3.939
    walkers:
      - {start: [16.313, 7.784], goal: [-2.0, -0.283], via: [[10.42, 7.775], [9.52, 7.632], [8.664, 7.289], [7.904, 6.768], [7.281, 6.103], [6.813, 5.294], [5.915, 2.52], [5.51, 1.561], [4.844, 0.727], [3.975, 0.12], [2.966, -0.218]], aggressive: false, speed: 0.843}
      - {start: [16.487, 6.8], goal: [-2.0, -1.267], via: [[10.578, 6.796], [9.835, 6.697], [9.196, 6.456], [8.61, 6.076], [8.098, 5.548], [7.746, 4.966], [6.875, 2.292], [6.397, 1.13], [5.553, 0.043], [4.459, -0.739], [3.172, -1.181]], aggressive: false, speed: 0.843}
      - {start: [4.761, 9.152], goal: [10.09, 4.253], aggressive: true, speed: 0.877}
      - {start: [10.833, 4.03], goal: [4.99, 9.401], aggressive: false, speed: 0.885}
      - {start: [4.147, 10.545], goal: [10.502, 4.702], aggressive: true, speed: 0.73}
  - name: test_000286_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.199, 0.0], [2.579, -0.013], [2.957, -0.05], [3.332, -0.113], [3.702, -0.201], [4.066, -0.312], [4.421, -0.448], [4.766, -0.607], [5.1, -0.788], [5.422, -0.991], [5.729, -1.215], [6.021, -1.459], [6.296, -1.722], [6.553, -2.002], [6.79, -2.299], [7.008, -2.611], [7.204, -2.936], [7.379, -3.274], [8.378, -5.376], [8.555, -5.719], [8.754, -6.048], [8.974, -6.364], [9.215, -6.665], [9.475, -6.949], [9.754, -7.215], [10.049, -7.462], [10.36, -7.688], [10.686, -7.894], [11.024, -8.078], [11.374, -8.239], [11.734, -8.376], [12.102, -8.489], [12.477, -8.578], [12.857, -8.641], [13.24, -8.68], [13.625, -8.692], [15.023, -8.692]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000286]
    static_positions: [[9.684, -3.607], [3.775, -1.879], [9.27, -6.686], [2.629, 1.14]]
    walkers:
      - {start: [7.562, -4.441], goal: [-2.0, -0.336], via: [[6.684, -2.735], [6.106, -2.011], [5.42, -1.405], [4.629, -0.917], [3.774, -0.574], [2.875, -0.381]], aggressive: false, speed: 0.818}
      - {start: [5.255, -1.165], goal: [-2.0, -0.236], via: [[4.454, -0.723], [3.602, -0.422], [2.708, -0.263]], aggressive: true, speed: 0.932}
      - {start: [6.436, -1.568], goal: [-2.0, 0.21], via: [[5.674, -0.916], [4.815, -0.4], [3.874, -0.035], [2.885, 0.167]], aggressive: false, speed: 0.862}
  - name: test_000287_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.582, 0.0], [7.869, -3.298], [3.735, -4.493]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000287]
    static_positions: [[3.24, 0.839], [2.345, 1.398], [2.306, 0.366], [7.524, -5.925], [6.681, -5.339]]
    start_offset: [-0.065, 0.305]
  - name: test_000288_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.123, 0.0], [2.514, -0.015], [2.902, -0.06], [3.285, -0.135], [3.662, -0.24], [4.03, -0.373], [4.386, -0.534], [4.729, -0.722], [5.056, -0.936], [5.365, -1.175], [5.656, -1.437], [7.132, -2.875], [7.387, -3.093], [7.668, -3.277], [7.971, -3.423], [8.289, -3.53], [8.619, -3.594], [8.954, -3.616], [11.643, -3.616]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000288]
    static_positions: [[6.427, 0.865], [5.167, 0.866], [5.187, -0.296], [6.277, -0.165]]
    start_offset: [0.098, -0.261]
  - name: test_000289_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.412, 0.0], [1.805, -0.02], [2.193, -0.079], [2.574, -0.178], [2.943, -0.314], [3.295, -0.487], [3.629, -0.695], [3.94, -0.936], [4.225, -1.206], [4.481, -1.504], [4.706, -1.827], [4.897, -2.17], [5.052, -2.531], [5.17, -2.906], [5.613, -4.608], [5.732, -4.969], [5.898, -5.311], [6.108, -5.629], [6.357, -5.916], [6.642, -6.168], [6.958, -6.38], [7.299, -6.55], [7.658, -6.672], [8.031, -6.747], [8.411, -6.772], [10.801, -6.772]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000289]
    static_positions: [[3.525, -0.532], [4.565, -0.207], [4.205, 0.772], [3.177, 0.639], [3.846, -5.299], [3.462, -6.381]]
    start_offset: [-0.373, -0.487]
    walkers:
      - {start: [8.491, -3.054], goal: [4.36, -8.839], aggressive: false, speed: 0.949}
      - {start: [9.305, -2.56], goal: [4.665, -9.056], aggressive: true, speed: 0.952}
  - name: test_000290_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.256, 3.93]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000290]
    walkers:
      - {start: [3.791, 1.399], goal: [3.031, 5.414], aggressive: false, speed: 0.404}
  - name: test_000291_straight_crossing
    group: straight
    path: {type: straight, length: 11.44}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000291]
    walkers:
      - {start: [3.705, 3.046], goal: [0.907, -2.544], aggressive: false, speed: 0.814}
      - {start: [0.906, -3.342], goal: [4.024, 2.886], aggressive: false, speed: 0.961}
  - name: test_000292_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.527, 0.0], [1.906, 0.018], [2.282, 0.073], [2.651, 0.165], [3.009, 0.291], [3.353, 0.452], [3.681, 0.645], [3.988, 0.868], [4.271, 1.121], [4.53, 1.4], [4.759, 1.702], [6.173, 3.762], [6.398, 4.068], [6.643, 4.36], [6.906, 4.635], [7.186, 4.893], [7.483, 5.132], [7.794, 5.351], [8.119, 5.55], [8.456, 5.727], [8.803, 5.883], [9.16, 6.015], [9.525, 6.124], [9.896, 6.21], [10.272, 6.271], [10.651, 6.308], [11.032, 6.32], [12.918, 6.32]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000292]
    start_offset: [-0.14, -0.045]
    walkers:
      - {start: [4.233, 1.308], goal: [-2.0, 0.156], via: [[3.53, 0.737], [2.7, 0.348], [1.8, 0.169]], aggressive: false, speed: 0.984}
      - {start: [14.413, 6.474], goal: [-2.0, 0.154], via: [[10.417, 6.44], [9.411, 6.251], [8.457, 5.896], [7.574, 5.385], [6.787, 4.732], [6.127, 3.959], [4.426, 1.522], [3.726, 0.869], [2.893, 0.414], [1.966, 0.184]], aggressive: false, speed: 0.759}
      - {start: [12.664, 6.215], goal: [-2.0, -0.105], via: [[10.761, 6.206], [9.836, 6.088], [8.938, 5.82], [8.097, 5.413], [7.329, 4.873], [6.664, 4.22], [4.424, 1.131], [3.662, 0.512], [2.779, 0.099], [1.824, -0.091]], aggressive: true, speed: 0.971}
  - name: test_000293_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.396, 0.0], [5.244, -3.076], [8.151, -4.977], [11.452, -5.113]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000293]
    start_offset: [-0.115, -0.438]
    walkers:
      - {start: [12.474, -5.02], goal: [-2.0, 0.135], via: [[8.532, -4.857], [7.709, -4.526], [5.306, -2.911], [3.782, -0.38], [2.932, 0.135]], aggressive: false, speed: 0.987}
      - {start: [12.517, -4.024], goal: [-2.0, 1.132], via: [[8.574, -3.861], [6.143, -2.37], [4.637, 0.133], [2.933, 1.132]], aggressive: false, speed: 0.987}
  - name: test_000294_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.856, 0.0], [3.244, -0.014], [3.629, -0.056], [4.011, -0.126], [4.387, -0.224], [4.754, -0.348], [5.112, -0.499], [5.457, -0.676], [5.789, -0.877], [6.106, -1.102], [6.405, -1.349], [6.686, -1.617], [6.946, -1.904], [7.185, -2.21], [7.401, -2.532], [7.593, -2.87], [7.76, -3.22], [7.902, -3.581], [8.016, -3.952], [8.104, -4.33], [8.164, -4.714], [8.513, -7.652], [8.583, -8.011], [8.704, -8.357], [8.873, -8.681], [9.087, -8.977], [9.343, -9.239], [9.633, -9.461], [9.952, -9.639], [10.294, -9.769], [10.651, -9.848], [11.016, -9.875], [12.45, -9.875]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000294]
    walkers:
      - {start: [8.231, -6.808], goal: [-2.0, -0.18], via: [[7.821, -3.932], [7.478, -3.049], [6.979, -2.239], [6.343, -1.539], [5.592, -0.969], [4.745, -0.54], [3.842, -0.278]], aggressive: false, speed: 0.823}
  - name: test_000295_circle_mixed
    group: circle
    path: {type: circle, diameter: 9.679, clockwise: false}
    static: 9
    regular: 2
    aggressive: 3
    seeds: [30000000295]
    static_positions: [[3.399, 4.9], [6.095, 5.772], [3.368, 5.845], [5.745, 7.235], [3.009, 6.692], [4.875, 8.782], [2.489, 7.323], [3.74, 9.743], [1.682, 7.887]]
    crowd_center: [-4.606, 7.938]
    crowd_radius: 4.382
  - name: test_000296_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.304, 0.0], [1.691, 0.02], [2.075, 0.079], [2.45, 0.176], [2.814, 0.312], [3.162, 0.483], [3.491, 0.689], [3.797, 0.927], [5.616, 2.496], [5.901, 2.72], [6.203, 2.918], [6.523, 3.088], [6.856, 3.229], [7.2, 3.34], [7.553, 3.419], [7.911, 3.468], [8.272, 3.484], [10.787, 3.484]]}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000296]
    static_positions: [[2.866, 2.04], [5.113, 0.238], [3.598, 2.614], [5.855, 0.744], [4.347, 3.204], [6.507, 1.408], [5.219, 3.979], [6.432, 4.484], [7.592, 1.958], [7.534, 4.79], [8.692, 4.886], [9.209, 2.027]]
    start_offset: [0.121, 0.309]
  - name: test_000297_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.901, 0.0], [4.056, -5.374]]}
    static: 0
    regular: 2
    aggressive: 2
    seeds: [30000000297]
    crowd_center: [4.031, -0.348]
    crowd_radius: 4.962
    start_offset: [-0.041, -0.116]
  - name: test_000298_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.552, 0.0], [2.947, -0.016], [3.339, -0.063], [3.726, -0.142], [4.106, -0.252], [4.475, -0.392], [4.832, -0.561], [5.174, -0.758], [5.5, -0.983], [5.806, -1.232], [6.091, -1.505], [6.353, -1.801], [6.591, -2.116], [6.802, -2.45], [6.986, -2.799], [7.142, -3.163], [7.268, -3.537], [7.363, -3.92], [7.427, -4.31], [7.459, -4.704], [7.46, -5.099], [7.35, -7.981], [7.35, -8.376], [7.381, -8.769], [7.441, -9.159], [7.531, -9.543], [7.65, -9.919], [7.798, -10.285], [7.973, -10.638], [8.174, -10.978], [8.401, -11.3], [8.652, -11.604], [8.926, -11.889], [9.22, -12.151], [9.534, -12.39], [9.865, -12.605], [10.212, -12.793], [10.572, -12.954], [10.943, -13.088], [11.323, -13.192], [11.711, -13.267], [12.102, -13.313], [12.497, -13.328], [14.234, -13.328]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000298]
    walkers:
      - {start: [11.833, -6.399], goal: [3.401, -11.423], aggressive: true, speed: 0.734}
      - {start: [2.327, -11.001], goal: [11.366, -5.615], aggressive: true, speed: 0.87}
      - {start: [12.859, -5.36], goal: [3.213, -11.108], aggressive: false, speed: 0.843}
      - {start: [9.041, -0.364], goal: [5.075, -5.011], aggressive: true, speed: 0.978}
      - {start: [4.083, -5.131], goal: [8.526, 0.075], aggressive: false, speed: 0.816}
      - {start: [9.907, 0.831], goal: [4.986, -4.935], aggressive: false, speed: 0.762}
      - {start: [3.549, -6.609], goal: [8.946, -0.284], aggressive: false, speed: 0.722}
  - name: test_000299_circle_standing
    group: circle
    path: {type: circle, diameter: 6.869, clockwise: false}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000299]
    static_positions: [[1.88, 6.288], [5.01, 3.584], [-0.094, 7.663], [-1.13, 4.075], [2.128, 1.884]]
  - name: test_000300_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.017, 0.0], [6.678, 1.671], [12.372, 1.861]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000300]
    static_positions: [[4.319, 2.059], [11.207, 0.494], [6.897, -0.491], [9.939, 0.281], [9.98, 1.723], [8.591, 1.665]]
    start_offset: [0.431, -0.106]
  - name: test_000301_straight_crossing
    group: straight
    path: {type: straight, length: 12.781}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000301]
    walkers:
      - {start: [6.705, 3.309], goal: [9.636, -3.025], aggressive: true, speed: 0.812}
      - {start: [9.905, -3.772], goal: [6.641, 3.28], aggressive: true, speed: 0.878}
      - {start: [5.877, 4.668], goal: [9.473, -3.101], aggressive: true, speed: 0.921}
      - {start: [5.402, 5.871], goal: [9.54, -3.07], aggressive: true, speed: 0.867}
      - {start: [1.848, 3.66], goal: [5.642, -3.528], aggressive: true, speed: 0.829}
      - {start: [1.765, 4.609], goal: [5.968, -3.356], aggressive: false, speed: 0.984}
      - {start: [0.691, 5.034], goal: [5.304, -3.706], aggressive: false, speed: 0.833}
      - {start: [6.714, -5.939], goal: [1.692, 3.578], aggressive: false, speed: 0.719}
  - name: test_000302_circle_crowd
    group: circle
    path: {type: circle, diameter: 7.391, clockwise: false}
    static: 0
    regular: 1
    aggressive: 1
    seeds: [30000000302]
    crowd_center: [-2.62, 5.682]
    crowd_radius: 4.517
  - name: test_000303_scurve_empty
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.131, 0.0], [2.51, 0.021], [2.884, 0.084], [3.249, 0.188], [3.6, 0.331], [3.934, 0.513], [4.245, 0.73], [4.53, 0.981], [4.786, 1.262], [5.009, 1.569], [5.196, 1.899], [5.347, 2.247], [5.457, 2.61], [5.527, 2.983], [5.555, 3.362], [5.589, 5.221], [5.616, 5.592], [5.685, 5.957], [5.793, 6.313], [5.94, 6.654], [6.124, 6.977], [6.342, 7.278], [6.593, 7.553], [6.872, 7.798], [7.176, 8.011], [7.503, 8.189], [7.847, 8.329], [8.204, 8.431], [8.571, 8.492], [8.942, 8.513], [10.007, 8.513]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000303]
    start_offset: [-0.27, -0.345]
  - name: test_000304_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.202, 0.0], [7.713, 3.323]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000304]
    static_positions: [[3.753, 2.146], [4.666, 2.923], [3.635, 3.316], [6.654, -0.121], [7.734, -0.133], [7.725, 0.888], [6.63, 0.892]]
    start_offset: [0.36, 0.305]
    walkers:
      - {start: [6.086, 1.909], goal: [9.024, 4.073], aggressive: false, speed: 0.342}
  - name: test_000305_straight_mixed
    group: straight
    path: {type: straight, length: 10.313}
    static: 10
    regular: 2
    aggressive: 1
    seeds: [30000000305]
    static_positions: [[4.334, -1.236], [5.381, -2.202], [5.738, -0.003], [7.839, 0.152], [1.299, 1.412], [1.693, -1.415], [2.289, 1.325], [2.704, -1.481], [3.183, 1.314], [4.125, 1.398]]
    crowd_center: [7.165, 0.388]
    crowd_radius: 4.487
    start_offset: [0.276, 0.042]
  - name: test_000306_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.028, 0.0], [5.001, 4.672], [10.528, 3.196]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000306]
    static_positions: [[3.639, -1.556], [4.32, -2.325]]
  - name: test_000307_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.226, 0.0], [8.521, -3.893], [5.901, -8.867]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000307]
    static_positions: [[10.218, -6.942], [8.933, -6.886], [9.511, -7.884]]
    start_offset: [0.008, 0.167]
    walkers:
      - {start: [6.275, -7.47], goal: [-2.0, -0.32], via: [[8.053, -4.095], [4.349, -0.543], [3.722, -0.32]], aggressive: false, speed: 0.673}
      - {start: [5.498, -6.973], goal: [-2.0, -1.239], via: [[7.268, -3.614], [7.224, -4.39], [3.695, -1.239]], aggressive: true, speed: 0.673}
  - name: test_000308_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.525, 0.0], [10.318, -3.433], [15.547, -1.77], [20.067, -2.622]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000308]
    crowd_center: [8.997, -2.363]
    crowd_radius: 4.022
  - name: test_000309_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.0, 0.0], [2.36, 0.018], [2.717, 0.07], [3.068, 0.157], [3.408, 0.278], [3.735, 0.431], [4.045, 0.616], [4.336, 0.829], [4.604, 1.07], [4.848, 1.336], [5.065, 1.624], [5.287, 1.93], [5.529, 2.22], [5.789, 2.494], [6.066, 2.751], [6.359, 2.989], [6.666, 3.207], [6.988, 3.405], [7.321, 3.582], [7.666, 3.737], [8.019, 3.869], [8.381, 3.978], [8.749, 4.063], [9.121, 4.124], [9.497, 4.16], [9.874, 4.173], [10.958, 4.173]]}
    static: 0
    regular: 3
    aggressive: 0
    seeds: [30000000309]
    crowd_center: [5.624, 3.625]
    crowd_radius: 4.212
  - name: test_000310_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.669, 0.0], [3.046, 0.013], [3.422, 0.05], [3.794, 0.113], [4.161, 0.2], [4.521, 0.312], [4.873, 0.447], [5.216, 0.606], [5.547, 0.787], [5.865, 0.99], [6.169, 1.214], [6.458, 1.457], [6.729, 1.719], [6.995, 1.974], [7.279, 2.209], [7.579, 2.423], [7.894, 2.614], [8.222, 2.782], [8.561, 2.926], [8.91, 3.044], [9.266, 3.137], [9.629, 3.204], [9.995, 3.244], [10.363, 3.257], [12.593, 3.257]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000310]
    static_positions: [[6.068, -0.788], [7.134, -0.421], [6.281, 0.229], [9.585, 0.487], [9.361, 1.458], [8.643, 0.731]]
  - name: test_000311_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.582, 0.0], [1.959, 0.02], [2.332, 0.081], [2.697, 0.182], [3.048, 0.321], [3.383, 0.497], [3.696, 0.707], [3.985, 0.951], [4.247, 1.224], [4.477, 1.523], [4.674, 1.846], [4.836, 2.188], [4.959, 2.545], [5.714, 5.174], [5.837, 5.527], [6.002, 5.862], [6.204, 6.176], [6.442, 6.464], [6.712, 6.722], [7.01, 6.947], [7.333, 7.135], [7.675, 7.284], [8.033, 7.392], [8.4, 7.458], [8.773, 7.48], [11.537, 7.48]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000311]
    static_positions: [[5.533, 5.085], [4.484, 5.361]]
    walkers:
      - {start: [0.126, 3.561], goal: [8.622, -0.325], aggressive: false, speed: 0.791}
      - {start: [8.98, -1.182], goal: [-0.136, 2.989], aggressive: false, speed: 0.856}
      - {start: [-1.579, 3.115], goal: [8.157, -1.34], aggressive: false, speed: 0.97}
  - name: test_000312_circle_groups
    group: circle
    path: {type: circle, diameter: 7.234, clockwise: false}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000312]
    static_positions: [[0.64, 5.794], [0.107, 4.856], [1.099, 4.435], [1.445, 5.272]]
  - name: test_000313_straight_crowd
    group: straight
    path: {type: straight, length: 11.882}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000313]
    crowd_center: [6.439, 0.966]
    crowd_radius: 3.526
    start_offset: [0.023, -0.424]
  - name: test_000314_straight_standing
    group: straight
    path: {type: straight, length: 6.572}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000314]
    static_positions: [[2.511, 0.725], [3.763, 1.579], [3.137, -1.455]]
  - name: test_000315_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 7.769, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000315]
    start_offset: [0.027, -0.147]
    walkers:
      - {start: [-2.274, -7.157], goal: [-1.997, 0.152], via: [[-1.39, -7.619], [-0.424, -7.847], [0.573, -7.828], [1.535, -7.561], [2.4, -7.065], [3.114, -6.369], [3.634, -5.518], [3.926, -4.564], [3.973, -3.567], [3.771, -2.596], [3.332, -1.7], [2.685, -0.941], [1.87, -0.366], [0.937, -0.012]], aggressive: true, speed: 0.89}
      - {start: [-2.97, -7.731], goal: [-1.974, 1.027], via: [[-1.906, -8.355], [-0.718, -8.691], [0.466, -8.722], [1.67, -8.448], [2.766, -7.88], [3.683, -7.054], [4.363, -6.024], [4.761, -4.856], [4.852, -3.625], [4.63, -2.411], [4.11, -1.292], [3.324, -0.34], [2.324, 0.383], [1.174, 0.831], [-0.002, 0.976]], aggressive: false, speed: 0.89}
      - {start: [-3.502, -8.426], goal: [-1.952, 1.902], via: [[-2.243, -9.163], [-0.932, -9.543], [0.527, -9.595], [1.952, -9.277], [3.25, -8.609], [4.337, -7.636], [5.143, -6.42], [5.617, -5.039], [5.726, -3.584], [5.465, -2.148], [4.85, -0.825], [3.92, 0.301], [2.737, 1.155], [1.376, 1.682], [0.022, 1.851]], aggressive: false, speed: 0.89}
  - name: test_000316_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.548, 0.0], [2.922, -0.013], [3.295, -0.052], [3.664, -0.117], [4.027, -0.207], [4.384, -0.323], [4.731, -0.463], [5.068, -0.626], [5.393, -0.813], [5.704, -1.022], [6.0, -1.252], [6.278, -1.502], [6.539, -1.771], [6.781, -2.057], [7.002, -2.36], [7.201, -2.677], [7.713, -3.557], [7.912, -3.872], [8.135, -4.171], [8.378, -4.452], [8.642, -4.715], [8.925, -4.958], [9.226, -5.178], [9.541, -5.376], [9.871, -5.55], [10.213, -5.698], [10.565, -5.821], [10.924, -5.917], [11.291, -5.986], [11.661, -6.028], [12.033, -6.042], [14.433, -6.042]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000316]
    start_offset: [0.469, 0.377]
    walkers:
      - {start: [7.221, -3.134], goal: [-2.0, -0.213], via: [[6.723, -2.338], [6.114, -1.643], [5.394, -1.07], [4.588, -0.635], [3.709, -0.348], [2.792, -0.222]], aggressive: false, speed: 0.69}
      - {start: [6.446, -3.543], goal: [-2.0, -1.088], via: [[6.0, -2.834], [5.478, -2.246], [4.883, -1.782], [4.238, -1.438], [3.5, -1.199], [2.751, -1.096]], aggressive: false, speed: 0.69}
  - name: test_000317_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.403, -4.075], [-3.227, -3.931], [-1.452, -8.789]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000317]
    start_offset: [-0.338, 0.041]
    walkers:
      - {start: [0.135, -12.678], goal: [-2.0, 0.156], via: [[-2.877, -4.435], [2.036, -4.221], [2.776, -3.549], [3.844, -0.826], [3.851, 0.156]], aggressive: true, speed: 0.684}
      - {start: [1.11, -12.435], goal: [-2.0, 1.155], via: [[-1.915, -4.158], [-2.929, -5.094], [1.965, -5.219], [3.691, -3.952], [4.763, -1.217], [3.875, 1.155]], aggressive: false, speed: 0.684}
  - name: test_000318_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.43, 0.0], [5.646, -3.916]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000318]
    walkers:
      - {start: [3.231, -0.257], goal: [6.132, -5.365], aggressive: false, speed: 0.357}
      - {start: [4.5, -1.486], goal: [6.558, -5.123], aggressive: false, speed: 0.608}
  - name: test_000319_straight_crowd
    group: straight
    path: {type: straight, length: 14.412}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000319]
    crowd_center: [5.936, 0.556]
    crowd_radius: 4.146
    start_offset: [0.134, -0.289]
  - name: test_000320_straight_crowd
    group: straight
    path: {type: straight, length: 10.569}
    static: 0
    regular: 1
    aggressive: 1
    seeds: [30000000320]
    crowd_center: [5.989, -0.551]
    crowd_radius: 4.847
  - name: test_000321_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.432, 0.0], [8.386, 4.106]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000321]
    static_positions: [[2.654, 0.137], [4.248, 2.101], [3.339, 2.396], [8.834, 0.66]]
    start_offset: [-0.412, -0.369]
  - name: test_000322_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.739, 0.0], [5.519, -4.314], [0.752, -3.475]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000322]
    start_offset: [0.133, 0.156]
    walkers:
      - {start: [6.052, -0.834], goal: [-2.0, 0.355], via: [[5.56, 0.355]], aggressive: false, speed: 0.7}
      - {start: [4.345, -0.195], goal: [-2.0, -0.195], aggressive: false, speed: 0.86}
      - {start: [5.371, -1.518], goal: [-2.0, -0.29], via: [[5.378, -0.29]], aggressive: false, speed: 0.859}
  - name: test_000323_straight_mixed
    group: straight
    path: {type: straight, length: 11.407}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000323]
    static_positions: [[1.159, 1.599], [1.616, -1.546], [2.185, 1.607], [2.687, -1.526]]
    walkers:
      - {start: [16.395, 0.135], goal: [-2.0, 0.135], aggressive: false, speed: 0.865}
      - {start: [8.512, -0.311], goal: [-2.0, -0.311], aggressive: false, speed: 0.748}
      - {start: [12.424, 0.188], goal: [-2.0, 0.188], aggressive: false, speed: 0.784}
  - name: test_000324_straight_crowd
    group: straight
    path: {type: straight, length: 9.074}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000324]
    crowd_center: [4.153, 0.917]
    crowd_radius: 4.432
    start_offset: [-0.223, 0.147]
  - name: test_000325_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.81, 0.0], [6.364, -2.867], [5.01, -7.211]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000325]
    start_offset: [-0.488, 0.099]
    walkers:
      - {start: [4.985, -0.717], goal: [4.384, -8.587], via: [[5.894, -2.394], [6.087, -3.124]], aggressive: false, speed: 0.589}
  - name: test_000326_straight_mixed
    group: straight
    path: {type: straight, length: 7.532}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000326]
    static_positions: [[1.206, 1.288], [1.856, -1.442], [2.477, 1.463], [3.149, -1.463]]
    start_offset: [-0.165, -0.346]
    walkers:
      - {start: [3.02, -0.125], goal: [9.032, -0.125], aggressive: false, speed: 0.506}
      - {start: [4.035, 0.148], goal: [9.032, 0.148], aggressive: false, speed: 0.494}
      - {start: [5.076, -0.152], goal: [9.032, -0.152], aggressive: false, speed: 0.503}
  - name: test_000327_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.278, 0.0], [1.649, -0.013], [2.017, -0.051], [2.382, -0.115], [2.741, -0.204], [3.094, -0.318], [3.438, -0.456], [3.771, -0.618], [4.092, -0.802], [4.4, -1.008], [4.693, -1.235], [4.969, -1.481], [5.228, -1.747], [6.551, -3.201], [6.823, -3.481], [7.115, -3.741], [7.424, -3.981], [7.749, -4.198], [8.088, -4.393], [8.44, -4.563], [8.803, -4.709], [9.175, -4.829], [9.555, -4.923], [9.94, -4.99], [10.329, -5.031], [10.72, -5.045], [12.968, -5.045]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000327]
    static_positions: [[4.607, 0.548], [8.329, -1.527]]
  - name: test_000328_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 4.458, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000328]
    start_offset: [-0.314, 0.161]
    walkers:
      - {start: [1.256, 4.533], goal: [-1.98, -0.487], via: [[2.123, 3.771], [2.579, 2.711], [2.537, 1.558], [2.004, 0.535], [1.084, -0.161], [-0.011, -0.398]], aggressive: false, speed: 0.635}
      - {start: [1.859, 5.21], goal: [-1.94, -1.373], via: [[2.89, 4.226], [3.465, 2.8], [3.377, 1.265], [2.641, -0.085], [1.4, -0.992], [0.005, -1.286]], aggressive: false, speed: 0.635}
      - {start: [2.393, 5.921], goal: [-1.901, -2.26], via: [[3.741, 4.546], [4.346, 2.919], [4.224, 0.997], [3.292, -0.689], [1.73, -1.816], [0.032, -2.173]], aggressive: false, speed: 0.635}
  - name: test_000329_circle_crossing
    group: circle
    path: {type: circle, diameter: 6.94, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000329]
    walkers:
      - {start: [-0.228, 3.556], goal: [5.998, 7.234], aggressive: false, speed: 0.752}
      - {start: [6.595, 7.794], goal: [-0.319, 3.709], aggressive: false, speed: 0.998}
      - {start: [-1.406, 2.407], goal: [6.196, 6.898], aggressive: true, speed: 0.999}
      - {start: [-2.363, 2.454], goal: [5.928, 7.352], aggressive: false, speed: 0.784}
      - {start: [0.3, 2.61], goal: [3.445, 9.923], aggressive: false, speed: 0.72}
      - {start: [4.625, 10.466], goal: [1.099, 2.267], aggressive: true, speed: 0.876}
      - {start: [-1.356, -0.957], goal: [3.342, 9.967], aggressive: false, speed: 0.894}
      - {start: [5.32, 12.271], goal: [1.031, 2.296], aggressive: true, speed: 0.737}
  - name: test_000330_straight_corridor
    group: straight
    path: {type: straight, length: 11.954}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000330]
    static_positions: [[2.254, 1.411], [2.908, -1.353], [3.571, 1.363], [4.247, -1.314], [4.965, 1.29], [5.651, -1.297], [6.266, 1.292], [6.968, -1.413], [7.699, 1.348], [8.35, -1.382], [9.074, 1.341], [9.678, -1.36]]
    start_offset: [-0.122, -0.092]
  - name: test_000331_circle_mixed
    group: circle
    path: {type: circle, diameter: 8.966, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000331]
    start_offset: [-0.253, 0.185]
    walkers:
      - {start: [-4.074, 5.686], goal: [-2.005, 0.19], via: [[-3.711, 6.551], [-3.166, 7.315], [-2.467, 7.941], [-1.647, 8.398], [-0.747, 8.664], [0.189, 8.726], [1.116, 8.581], [1.989, 8.236], [2.764, 7.708], [3.405, 7.022], [3.88, 6.213], [4.165, 5.319], [4.247, 4.384], [4.121, 3.454], [3.795, 2.574], [3.283, 1.787], [2.611, 1.132], [1.812, 0.64], [0.924, 0.336]], aggressive: false, speed: 0.801}
      - {start: [1.902, 6.146], goal: [-1.181, 12.063], aggressive: true, speed: 0.781}
      - {start: [-1.545, 12.578], goal: [1.826, 6.107], aggressive: false, speed: 0.954}
      - {start: [0.626, 4.252], goal: [6.817, 9.824], aggressive: false, speed: 0.955}
      - {start: [7.125, 10.477], goal: [0.439, 4.46], aggressive: false, speed: 0.736}
  - name: test_000332_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.106, 0.0], [8.991, 2.186], [13.288, 1.795]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000332]
    start_offset: [0.234, 0.271]
    walkers:
      - {start: [3.382, 4.287], goal: [5.498, -3.905], aggressive: false, speed: 0.813}
      - {start: [3.278, 5.227], goal: [5.627, -3.872], aggressive: false, speed: 0.793}
      - {start: [2.574, 6.012], goal: [5.158, -3.993], aggressive: true, speed: 0.927}
      - {start: [4.017, 3.299], goal: [9.319, -0.844], aggressive: false, speed: 0.771}
      - {start: [10.195, -1.472], goal: [4.044, 3.334], aggressive: false, speed: 0.824}
      - {start: [2.42, 4.755], goal: [9.42, -0.715], aggressive: false, speed: 0.853}
      - {start: [5.6, 0.562], goal: [14.773, 1.562], via: [[9.07, 2.072]], aggressive: false, speed: 0.685}
      - {start: [6.222, 1.212], goal: [14.804, 1.9], via: [[8.969, 2.406]], aggressive: false, speed: 0.545}
      - {start: [2.51, -0.062], goal: [14.776, 1.597], via: [[3.491, -0.062], [4.47, 0.094], [8.947, 2.098]], aggressive: true, speed: 0.554}
  - name: test_000333_straight_mixed
    group: straight
    path: {type: straight, length: 12.807}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000333]
    crowd_center: [8.23, -0.491]
    crowd_radius: 4.135
    start_offset: [0.343, -0.107]
    walkers:
      - {start: [4.982, -0.1], goal: [-2.0, -0.1], aggressive: true, speed: 0.812}
      - {start: [9.36, 0.237], goal: [-2.0, 0.237], aggressive: true, speed: 0.614}
      - {start: [9.095, 1.181], goal: [-2.0, 1.181], aggressive: true, speed: 0.614}
  - name: test_000334_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 7.947, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000334]
    walkers:
      - {start: [-2.173, 7.101], goal: [-2.003, 0.114], via: [[-1.332, 7.542], [-0.407, 7.76], [0.543, 7.743], [1.459, 7.492], [2.284, 7.021], [2.967, 6.361], [3.466, 5.553], [3.749, 4.646], [3.799, 3.697], [3.612, 2.766], [3.201, 1.909], [2.591, 1.181], [1.819, 0.627], [0.935, 0.281]], aggressive: false, speed: 0.743}
      - {start: [-1.663, 6.259], goal: [-2.028, 1.096], via: [[-1.092, 6.58], [-0.462, 6.761], [0.192, 6.794], [0.891, 6.655], [1.484, 6.378], [1.999, 5.972], [2.436, 5.409], [2.699, 4.809], [2.819, 4.165], [2.788, 3.51], [2.584, 2.828], [2.25, 2.264], [1.796, 1.792], [1.246, 1.436], [0.571, 1.206]], aggressive: false, speed: 0.743}
  - name: test_000335_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.55, 0.0], [9.633, 1.859], [8.547, 7.698]]}
    static: 4
    regular: 3
    aggressive: 1
    seeds: [30000000335]
    static_positions: [[3.526, 2.072], [4.482, 1.357], [5.087, 2.226], [4.273, 2.902]]
    crowd_center: [10.04, 3.023]
    crowd_radius: 4.721
    walkers:
      - {start: [2.646, 0.101], goal: [8.174, 9.154], via: [[4.573, 0.116], [9.183, 1.802], [9.43, 2.398]], aggressive: false, speed: 0.617}
      - {start: [4.583, 0.277], goal: [8.028, 9.127], via: [[9.17, 1.954]], aggressive: false, speed: 0.674}
      - {start: [5.748, 0.137], goal: [8.551, 9.224], via: [[9.396, 1.471], [9.794, 2.542]], aggressive: true, speed: 0.504}
  - name: test_000336_straight_standing
    group: straight
    path: {type: straight, length: 10.667}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000336]
    static_positions: [[2.504, -0.002], [3.331, -2.059], [5.029, -0.17], [2.543, -1.343], [8.426, 0.022], [5.753, -2.411]]
    start_offset: [-0.415, -0.376]
  - name: test_000337_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.534, 4.928], [3.476, 9.731]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000337]
    static_positions: [[5.371, 3.503], [4.452, 3.749], [4.078, 2.813], [5.075, 2.488], [0.955, 7.72], [1.886, 7.51], [1.691, 8.497]]
  - name: test_000338_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.982, 0.0], [2.37, 0.016], [2.756, 0.063], [3.137, 0.142], [3.51, 0.252], [3.873, 0.391], [4.223, 0.56], [4.559, 0.756], [4.877, 0.98], [5.176, 1.228], [5.454, 1.5], [5.708, 1.794], [5.938, 2.108], [6.326, 2.684], [6.553, 2.999], [6.8, 3.298], [7.065, 3.581], [7.349, 3.846], [7.65, 4.091], [7.965, 4.317], [8.295, 4.521], [8.638, 4.704], [8.991, 4.863], [9.355, 5.0], [9.726, 5.112], [10.104, 5.2], [10.487, 5.263], [10.873, 5.301], [11.261, 5.313], [13.96, 5.313]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000338]
    static_positions: [[7.279, 6.347], [10.228, 5.951]]
    walkers:
      - {start: [16.713, 5.091], goal: [-2.0, -0.222], via: [[10.844, 5.074], [9.907, 4.926], [9.017, 4.631], [8.181, 4.189], [7.431, 3.619], [6.779, 2.925], [5.604, 1.341], [4.824, 0.671], [3.924, 0.176], [2.947, -0.124]], aggressive: false, speed: 0.898}
      - {start: [14.752, 5.217], goal: [-2.0, -0.096], via: [[10.834, 5.2], [9.88, 5.049], [8.966, 4.747], [8.113, 4.295], [7.345, 3.712], [6.683, 3.006], [5.511, 1.427], [4.752, 0.775], [3.876, 0.293], [2.922, -0.0]], aggressive: true, speed: 0.709}
  - name: test_000339_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.729, 0.0], [6.519, -2.269]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000339]
    static_positions: [[2.857, 2.014], [1.484, 1.508], [1.842, -1.521], [2.718, -1.619], [4.427, -2.069], [7.147, -0.426], [4.877, -2.715]]
  - name: test_000340_straight_crossing
    group: straight
    path: {type: straight, length: 6.276}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000340]
    start_offset: [-0.444, -0.057]
    walkers:
      - {start: [3.967, 4.686], goal: [2.967, -4.595], aggressive: false, speed: 0.813}
      - {start: [3.822, -5.459], goal: [4.904, 4.585], aggressive: false, speed: 0.858}
      - {start: [4.517, 3.532], goal: [3.795, -3.651], aggressive: false, speed: 0.86}
      - {start: [3.676, -4.367], goal: [4.47, 3.537], aggressive: true, speed: 0.8}
      - {start: [3.865, 5.557], goal: [2.949, -3.566], aggressive: true, speed: 0.703}
  - name: test_000341_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.969, 0.0], [7.767, -3.884], [10.456, -5.397], [9.058, -9.239]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000341]
    static_positions: [[5.627, -4.369], [8.843, -3.436]]
    start_offset: [-0.237, -0.272]
    walkers:
      - {start: [9.192, -8.258], goal: [-2.0, -0.209], via: [[10.185, -5.529], [7.976, -4.241], [7.318, -3.411], [6.098, -0.776], [5.743, -0.209]], aggressive: false, speed: 0.705}
      - {start: [4.92, 0.068], goal: [-2.0, 0.068], aggressive: false, speed: 0.801}
      - {start: [7.231, -2.064], goal: [-2.0, 0.278], via: [[6.44, -0.355], [5.532, 0.278]], aggressive: false, speed: 0.965}
  - name: test_000342_circle_corridor
    group: circle
    path: {type: circle, diameter: 5.166, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000342]
    static_positions: [[-2.829, -5.429], [-1.015, -3.211], [-3.88, -3.622], [-3.987, -1.963], [-1.048, -2.064], [-3.044, -0.098]]
    start_offset: [-0.385, 0.475]
  - name: test_000343_straight_mixed
    group: straight
    path: {type: straight, length: 8.592}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000343]
    static_positions: [[1.551, 1.368], [2.056, -1.317], [2.593, 1.304], [3.097, -1.354], [3.69, 1.307]]
    walkers:
      - {start: [11.902, -0.306], goal: [-2.0, -0.306], aggressive: false, speed: 0.702}
      - {start: [10.542, 0.062], goal: [-2.0, 0.062], aggressive: true, speed: 0.86}
  - name: test_000344_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.073, 3.505], [6.073, 3.472], [9.231, 7.788]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000344]
    static_positions: [[1.381, 1.563], [3.369, 5.082], [4.726, 4.997]]
    start_offset: [-0.224, -0.074]
  - name: test_000345_circle_head_on
    group: circle
    path: {type: circle, diameter: 9.511, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000345]
    start_offset: [0.247, 0.27]
    walkers:
      - {start: [-4.98, -6.081], goal: [-1.991, 0.441], via: [[-4.609, -7.061], [-4.048, -7.946], [-3.332, -8.688], [-2.468, -9.28], [-1.501, -9.686], [-0.473, -9.888], [0.574, -9.878], [1.582, -9.661], [2.542, -9.239], [3.396, -8.632], [4.11, -7.865], [4.654, -6.97], [5.006, -5.983], [5.15, -4.962], [5.085, -3.916], [4.81, -2.905], [4.337, -1.971], [3.684, -1.151], [2.893, -0.49], [1.97, 0.007], [0.966, 0.307]], aggressive: false, speed: 0.606}
      - {start: [-1.935, -9.517], goal: [-1.991, 0.428], via: [[-0.91, -9.814], [0.155, -9.893], [1.213, -9.751], [2.219, -9.393], [3.116, -8.845], [3.893, -8.113], [4.502, -7.236], [4.917, -6.253], [5.12, -5.205], [5.103, -4.137], [4.865, -3.097], [4.417, -2.127], [3.779, -1.272], [2.978, -0.566], [2.049, -0.041], [1.031, 0.28]], aggressive: false, speed: 0.914}
  - name: test_000346_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.855, 0.0], [3.25, 0.023], [3.639, 0.094], [4.017, 0.209], [4.379, 0.369], [4.719, 0.571], [5.033, 0.812], [5.316, 1.088], [5.564, 1.395], [5.774, 1.73], [5.943, 2.088], [6.068, 2.463], [6.327, 3.427], [6.443, 3.803], [6.584, 4.171], [6.75, 4.529], [6.94, 4.874], [7.153, 5.205], [7.389, 5.52], [7.646, 5.819], [7.923, 6.099], [8.218, 6.36], [8.531, 6.6], [8.859, 6.817], [9.202, 7.012], [9.557, 7.182], [9.923, 7.328], [10.298, 7.448], [10.681, 7.542], [11.069, 7.61], [11.461, 7.65], [11.855, 7.664], [13.627, 7.664]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000346]
    start_offset: [-0.328, -0.088]
    walkers:
      - {start: [3.071, 4.322], goal: [7.079, -2.601], aggressive: false, speed: 0.724}
      - {start: [7.629, -3.443], goal: [3.117, 4.349], aggressive: true, speed: 0.997}
      - {start: [2.018, 6.032], goal: [7.033, -2.628], aggressive: false, speed: 1.0}
      - {start: [8.355, -5.343], goal: [2.837, 4.186], aggressive: true, speed: 0.926}
      - {start: [0.822, 7.66], goal: [6.843, -2.738], aggressive: false, speed: 0.706}
      - {start: [9.894, -6.772], goal: [3.37, 4.495], aggressive: false, speed: 0.932}
  - name: test_000347_circle_crowd
    group: circle
    path: {type: circle, diameter: 7.496, clockwise: false}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [30000000347]
    crowd_center: [-1.785, 7.317]
    crowd_radius: 3.546
  - name: test_000348_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.848, 0.0], [5.164, -3.947], [8.742, -2.159], [9.615, -6.654]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000348]
    static_positions: [[7.334, -4.686], [7.86, -5.817], [8.431, -4.91]]
  - name: test_000349_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.189, 0.0], [2.559, -0.018], [2.926, -0.07], [3.287, -0.157], [3.638, -0.277], [3.976, -0.43], [4.297, -0.614], [4.601, -0.828], [4.882, -1.07], [5.14, -1.336], [5.371, -1.626], [5.573, -1.937], [5.746, -2.265], [5.887, -2.608], [6.684, -4.847], [6.833, -5.214], [7.014, -5.567], [7.225, -5.903], [7.465, -6.218], [7.731, -6.512], [8.023, -6.781], [8.336, -7.023], [8.67, -7.237], [9.021, -7.421], [9.387, -7.574], [9.764, -7.694], [10.151, -7.78], [10.544, -7.832], [10.94, -7.849], [13.92, -7.849]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000349]
    static_positions: [[7.163, -2.359], [10.266, -6.582], [6.364, -4.284], [5.217, -1.406], [3.302, 2.035], [3.245, -0.208]]
    start_offset: [-0.315, -0.124]
    walkers:
      - {start: [11.642, -8.946], goal: [-2.0, -1.097], via: [[10.615, -8.933], [9.391, -8.725], [8.285, -8.274], [7.258, -7.565], [6.45, -6.697], [5.811, -5.611], [4.8, -2.849], [4.442, -2.222], [3.941, -1.707], [3.374, -1.362], [2.704, -1.149]], aggressive: false, speed: 0.812}
  - name: test_000350_circle_crowd
    group: circle
    path: {type: circle, diameter: 8.665, clockwise: false}
    static: 0
    regular: 2
    aggressive: 2
    seeds: [30000000350]
    crowd_center: [3.729, 6.409]
    crowd_radius: 3.606
    start_offset: [-0.254, 0.372]
  - name: test_000351_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.247, clockwise: true}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000351]
    static_positions: [[5.254, -2.408]]
    walkers:
      - {start: [-2.752, -4.997], goal: [-1.992, 0.27], via: [[-2.03, -5.761], [-1.106, -6.263], [-0.072, -6.451], [0.969, -6.307], [1.914, -5.846], [2.667, -5.114], [3.155, -4.183], [3.328, -3.146], [3.169, -2.107], [2.694, -1.169], [1.951, -0.426], [1.012, 0.048], [-0.014, 0.207]], aggressive: false, speed: 0.736}
      - {start: [-3.49, -5.634], goal: [-1.961, 1.24], via: [[-2.534, -6.597], [-1.396, -7.19], [-0.059, -7.422], [1.284, -7.226], [2.499, -6.621], [3.465, -5.667], [4.085, -4.46], [4.298, -3.12], [4.083, -1.78], [3.461, -0.574], [2.493, 0.378], [1.278, 0.981], [0.01, 1.177]], aggressive: false, speed: 0.736}
  - name: test_000352_circle_mixed
    group: circle
    path: {type: circle, diameter: 6.259, clockwise: true}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [30000000352]
    crowd_center: [-3.582, -4.386]
    crowd_radius: 4.112
    start_offset: [0.326, 0.434]
    walkers:
      - {start: [3.163, -2.175], goal: [-1.993, 0.239], via: [[2.788, -1.358], [2.206, -0.671], [1.462, -0.167], [0.597, 0.12]], aggressive: false, speed: 0.851}
  - name: test_000353_circle_empty
    group: circle
    path: {type: circle, diameter: 5.617, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000353]
  - name: test_000354_straight_empty
    group: straight
    path: {type: straight, length: 11.804}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000354]
    start_offset: [-0.334, -0.494]
  - name: test_000355_circle_corridor
    group: circle
    path: {type: circle, diameter: 7.132, clockwise: true}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [30000000355]
    static_positions: [[2.072, 0.867], [1.182, -1.663], [3.221, 0.105], [4.106, -0.863], [1.914, -2.685], [4.696, -2.294], [4.919, -3.753], [2.168, -3.956], [4.618, -5.247], [3.963, -6.448]]
  - name: test_000356_straight_crossing
    group: straight
    path: {type: straight, length: 10.27}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000356]
    walkers:
      - {start: [7.554, 2.854], goal: [5.799, -3.005], aggressive: false, speed: 0.967}
      - {start: [7.432, 3.646], goal: [5.469, -2.906], aggressive: true, speed: 0.709}
      - {start: [7.759, 4.824], goal: [5.446, -2.899], aggressive: false, speed: 0.901}
  - name: test_000357_circle_standing
    group: circle
    path: {type: circle, diameter: 8.28, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000357]
    static_positions: [[-3.072, 3.654], [-0.787, 8.322]]
    start_offset: [-0.401, -0.482]
  - name: test_000358_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.229, 0.0], [1.607, -0.019], [1.98, -0.077], [2.345, -0.172], [2.699, -0.304], [3.038, -0.472], [3.357, -0.673], [3.655, -0.905], [3.927, -1.167], [4.171, -1.455], [4.385, -1.767], [4.566, -2.098], [4.712, -2.447], [4.822, -2.808], [4.894, -3.179], [5.199, -5.317], [5.28, -5.693], [5.414, -6.052], [5.598, -6.389], [5.828, -6.697], [6.099, -6.969], [6.406, -7.199], [6.743, -7.383], [7.103, -7.517], [7.478, -7.599], [7.861, -7.626], [9.223, -7.626]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000358]
    static_positions: [[7.014, -7.535], [3.786, 0.951]]
    walkers:
      - {start: [6.984, 2.167], goal: [0.47, -4.118], aggressive: false, speed: 0.89}
      - {start: [8.121, 2.342], goal: [0.931, -4.595], aggressive: false, speed: 0.868}
      - {start: [8.231, -4.861], goal: [1.98, -5.163], aggressive: true, speed: 0.884}
      - {start: [9.133, -3.855], goal: [1.934, -4.202], aggressive: true, speed: 0.916}
  - name: test_000359_straight_mixed
    group: straight
    path: {type: straight, length: 14.908}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000359]
    static_positions: [[3.919, 1.37], [4.511, -1.322], [5.169, 1.325], [12.408, -1.927], [6.644, 1.937]]
    walkers:
      - {start: [9.833, 3.689], goal: [10.518, -3.689], aggressive: false, speed: 0.702}
      - {start: [9.456, 4.477], goal: [10.217, -3.717], aggressive: true, speed: 0.98}
  - name: test_000360_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.672, 0.0], [3.679, 3.468], [-1.846, 4.389], [1.559, 8.987]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000360]
    start_offset: [0.257, 0.477]
    walkers:
      - {start: [4.263, 12.463], goal: [-2.0, -0.104], via: [[-1.519, 4.655], [3.631, 3.566], [5.668, 0.216], [4.801, -0.104]], aggressive: false, speed: 0.754}
      - {start: [5.095, 11.908], goal: [-2.0, -1.103], via: [[-0.698, 4.086], [-1.053, 5.375], [4.069, 4.464], [5.072, 3.258], [6.527, 0.726], [4.813, -1.103]], aggressive: false, speed: 0.754}
      - {start: [6.033, 11.497], goal: [-2.0, -2.102], via: [[0.192, 3.61], [-1.026, 6.383], [3.815, 5.576], [5.893, 3.833], [7.36, 1.28], [4.871, -2.102]], aggressive: true, speed: 0.754}
  - name: test_000361_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.824, 5.343], [-2.105, 3.656], [-3.747, 6.752]]}
    static: 0
    regular: 4
    aggressive: 2
    seeds: [30000000361]
    crowd_center: [3.709, 2.827]
    crowd_radius: 4.477
    start_offset: [0.496, 0.324]
  - name: test_000362_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.164, 0.0], [1.562, 0.019], [1.957, 0.077], [2.345, 0.172], [2.721, 0.304], [3.083, 0.472], [3.427, 0.675], [3.75, 0.909], [4.049, 1.173], [4.321, 1.465], [4.563, 1.782], [4.774, 2.12], [4.951, 2.478], [5.093, 2.851], [5.199, 3.236], [5.266, 3.629], [5.296, 4.027], [5.334, 5.503], [5.366, 5.882], [5.444, 6.255], [5.564, 6.616], [5.727, 6.961], [5.93, 7.283], [6.169, 7.58], [6.442, 7.846], [6.744, 8.077], [7.072, 8.271], [7.421, 8.425], [7.785, 8.537], [8.16, 8.604], [8.54, 8.627], [11.063, 8.627]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000362]
    static_positions: [[2.702, 1.823], [4.791, 0.172], [3.329, 2.311], [5.87, 1.147], [6.437, 2.577], [3.907, 3.563], [6.596, 3.874]]
    walkers:
      - {start: [5.175, 5.247], goal: [-1.5, 0.153], via: [[5.074, 3.408], [4.815, 2.556], [4.365, 1.775], [3.755, 1.117], [3.02, 0.615], [2.18, 0.289], [1.291, 0.159]], aggressive: false, speed: 0.672}
  - name: test_000363_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.609, 0.0], [5.147, -2.931], [9.962, -2.552]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000363]
    static_positions: [[1.03, 1.293], [1.477, -1.338], [2.013, 1.422], [3.241, -2.242], [6.955, -1.463], [7.659, -4.166], [7.864, -1.31], [8.563, -3.965]]
    walkers:
      - {start: [9.512, -2.643], goal: [-1.5, -0.055], via: [[5.599, -2.951], [4.836, -2.457], [3.924, -0.719], [3.406, -0.055]], aggressive: false, speed: 0.639}
  - name: test_000364_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.01, 0.0], [1.407, -0.015], [1.802, -0.058], [2.192, -0.131], [2.577, -0.232], [2.952, -0.361], [3.318, -0.517], [3.671, -0.7], [4.009, -0.908], [4.331, -1.141], [4.636, -1.396], [4.92, -1.673], [5.184, -1.97], [5.425, -2.286], [5.642, -2.619], [5.835, -2.967], [7.097, -5.463], [7.281, -5.785], [7.495, -6.086], [7.739, -6.365], [8.01, -6.618], [8.304, -6.842], [8.619, -7.036], [8.953, -7.197], [9.3, -7.325], [9.659, -7.416], [10.025, -7.472], [10.395, -7.49], [13.134, -7.49]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000364]
    walkers:
      - {start: [11.493, -4.865], goal: [8.359, -10.287], aggressive: false, speed: 0.855}
      - {start: [8.11, -10.901], goal: [11.572, -4.91], aggressive: false, speed: 0.947}
      - {start: [12.335, -3.836], goal: [8.544, -10.394], aggressive: true, speed: 0.896}
      - {start: [11.906, -2.83], goal: [7.787, -9.956], aggressive: true, speed: 0.842}
      - {start: [8.309, 1.69], goal: [0.556, -4.121], aggressive: false, speed: 0.709}
      - {start: [-0.367, -4.283], goal: [8.055, 2.029], aggressive: true, speed: 0.811}
      - {start: [9.53, 2.849], goal: [0.439, -3.965], aggressive: false, speed: 0.807}
      - {start: [10.261, 3.268], goal: [0.501, -4.047], aggressive: false, speed: 0.837}
  - name: test_000365_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.145, 0.0], [8.987, 3.215]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000365]
    start_offset: [-0.135, -0.076]
    walkers:
      - {start: [5.2, 4.654], goal: [7.476, -1.529], aggressive: false, speed: 0.74}
      - {start: [7.918, -2.396], goal: [5.308, 4.694], aggressive: true, speed: 0.811}
      - {start: [4.6, 6.491], goal: [7.544, -1.505], aggressive: true, speed: 0.73}
      - {start: [9.262, -3.959], goal: [5.984, 4.943], aggressive: false, speed: 0.851}
      - {start: [3.862, 8.277], goal: [7.473, -1.531], aggressive: false, speed: 0.926}
      - {start: [9.215, -6.034], goal: [5.271, 4.68], aggressive: false, speed: 0.799}
  - name: test_000366_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.813, 0.0], [3.21, 0.028], [3.6, 0.112], [3.974, 0.25], [4.324, 0.44], [4.645, 0.677], [4.928, 0.957], [5.169, 1.275], [5.363, 1.623], [5.506, 1.995], [5.595, 2.383], [6.002, 5.0], [6.078, 5.385], [6.187, 5.763], [6.326, 6.13], [6.495, 6.484], [6.694, 6.823], [6.919, 7.145], [7.171, 7.446], [7.447, 7.725], [7.745, 7.981], [8.064, 8.211], [8.4, 8.413], [8.752, 8.587], [9.118, 8.731], [9.494, 8.844], [9.878, 8.925], [10.268, 8.974], [10.66, 8.99], [12.145, 8.99]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000366]
    walkers:
      - {start: [2.411, 5.496], goal: [9.695, 5.061], aggressive: false, speed: 0.752}
      - {start: [1.4, 5.286], goal: [9.679, 4.792], aggressive: false, speed: 0.922}
      - {start: [1.27, 3.446], goal: [10.094, 2.455], aggressive: true, speed: 0.832}
      - {start: [11.005, 2.91], goal: [1.332, 3.997], aggressive: false, speed: 0.782}
  - name: test_000367_straight_mixed
    group: straight
    path: {type: straight, length: 13.025}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000367]
    static_positions: [[0.965, 1.446], [1.71, -1.461], [2.199, 1.381], [2.724, -1.497], [3.406, 1.523], [3.912, -1.586]]
    start_offset: [-0.449, -0.369]
    walkers:
      - {start: [6.76, 4.769], goal: [4.837, -4.925], aggressive: true, speed: 0.701}
      - {start: [7.013, 6.193], goal: [4.808, -4.919], aggressive: true, speed: 0.742}
  - name: test_000368_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.157, 0.0], [1.551, -0.024], [1.94, -0.094], [2.318, -0.21], [2.679, -0.37], [3.019, -0.572], [3.333, -0.813], [3.615, -1.089], [3.863, -1.397], [4.072, -1.732], [4.24, -2.09], [4.396, -2.447], [4.575, -2.792], [4.777, -3.125], [5.0, -3.444], [5.244, -3.747], [5.508, -4.034], [5.79, -4.302], [6.089, -4.552], [6.404, -4.781], [6.733, -4.988], [7.075, -5.174], [7.429, -5.336], [7.793, -5.475], [8.165, -5.589], [8.544, -5.678], [8.928, -5.742], [9.315, -5.781], [9.704, -5.794], [10.73, -5.794]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000368]
    static_positions: [[9.167, -3.944], [3.102, -4.272], [4.521, -2.421], [6.858, -6.117], [7.951, -5.533]]
  - name: test_000369_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.689, 0.0], [3.083, 0.022], [3.473, 0.089], [3.852, 0.199], [4.217, 0.351], [4.563, 0.543], [4.884, 0.773], [5.178, 1.038], [5.439, 1.334], [5.666, 1.658], [5.855, 2.005], [6.004, 2.371], [6.11, 2.752], [6.173, 3.142], [6.332, 4.683], [6.39, 5.074], [6.481, 5.457], [6.605, 5.832], [6.76, 6.194], [6.946, 6.542], [7.162, 6.872], [7.405, 7.183], [7.674, 7.471], [7.967, 7.735], [8.281, 7.973], [8.615, 8.183], [8.966, 8.363], [9.331, 8.513], [9.707, 8.63], [10.093, 8.715], [10.484, 8.766], [10.878, 8.783], [13.561, 8.783]]}
    static: 14
    regular: 0
    aggressive: 0
    seeds: [30000000369]
    static_positions: [[4.82, 4.51], [7.817, 4.674], [5.159, 6.041], [7.994, 5.514], [5.83, 7.519], [8.548, 6.237], [6.9, 8.667], [9.133, 6.822], [8.372, 9.501], [9.962, 7.299], [10.066, 10.165], [10.831, 7.302], [11.404, 10.191], [12.108, 7.248]]
    walkers:
      - {start: [12.684, 8.97], goal: [-1.5, 0.187], via: [[10.738, 8.964], [9.74, 8.827], [8.799, 8.487], [7.946, 7.953], [7.222, 7.248], [6.665, 6.412], [6.294, 5.471], [5.875, 2.602], [5.505, 1.761], [4.926, 1.063], [4.172, 0.543], [3.31, 0.25]], aggressive: false, speed: 0.785}
  - name: test_000370_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.374, 0.0], [4.253, 2.967], [3.963, 7.047]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000370]
    static_positions: [[2.591, 3.358], [4.035, 2.327], [5.217, 4.842], [4.251, 5.406], [1.973, 4.555]]
    start_offset: [-0.274, 0.094]
  - name: test_000371_straight_head_on_group
    group: straight
    path: {type: straight, length: 7.445}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000371]
    walkers:
      - {start: [8.09, 0.167], goal: [-2.0, 0.167], aggressive: false, speed: 0.95}
      - {start: [7.968, 1.105], goal: [-2.0, 1.105], aggressive: false, speed: 0.95}
  - name: test_000372_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.865, 0.0], [3.252, 0.017], [3.636, 0.066], [4.014, 0.149], [4.383, 0.263], [4.742, 0.409], [5.087, 0.585], [5.415, 0.79], [5.724, 1.022], [6.013, 1.28], [6.278, 1.562], [6.518, 1.866], [6.943, 2.453], [7.185, 2.753], [7.457, 3.026], [7.756, 3.269], [8.079, 3.479], [8.422, 3.654], [8.781, 3.792], [9.153, 3.892], [9.533, 3.952], [9.918, 3.973], [11.86, 3.973]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000372]
    static_positions: [[8.5, 1.494], [9.282, 2.249], [8.132, 2.565], [7.375, 0.712], [6.718, 1.512], [2.875, 0.149], [6.442, 0.151], [9.716, 4.857]]
    start_offset: [-0.244, -0.201]
    walkers:
      - {start: [12.231, 8.056], goal: [9.184, -0.385], aggressive: false, speed: 0.898}
      - {start: [13.846, 12.296], goal: [9.259, -0.412], aggressive: false, speed: 0.746}
  - name: test_000373_circle_groups
    group: circle
    path: {type: circle, diameter: 5.306, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000373]
    static_positions: [[-3.665, -2.184], [-4.8, -2.384], [-1.864, -6.398], [-3.034, -6.336], [-3.127, -7.369], [-1.996, -7.489]]
    start_offset: [-0.199, -0.308]
  - name: test_000374_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.161, 0.0], [8.392, -4.964], [11.89, -3.023], [9.644, 0.287]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000374]
    static_positions: [[5.74, -3.078], [4.944, -2.109], [4.643, -3.128], [3.378, 1.306], [3.744, -1.521], [3.973, -2.697]]
    start_offset: [-0.193, -0.324]
    walkers:
      - {start: [10.11, 0.112], goal: [-2.0, -0.287], via: [[11.758, -2.317], [11.694, -3.46], [9.128, -4.884], [7.961, -4.828], [5.292, -0.728], [4.849, -0.287]], aggressive: true, speed: 0.983}
  - name: test_000375_straight_along
    group: straight
    path: {type: straight, length: 11.107}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000375]
    start_offset: [0.248, -0.104]
    walkers:
      - {start: [6.449, 0.028], goal: [12.607, 0.028], aggressive: true, speed: 0.644}
  - name: test_000376_circle_crowd
    group: circle
    path: {type: circle, diameter: 6.422, clockwise: true}
    static: 0
    regular: 1
    aggressive: 1
    seeds: [30000000376]
    crowd_center: [-1.915, -6.896]
    crowd_radius: 3.538
    start_offset: [0.243, -0.135]
  - name: test_000377_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.87, 0.0], [5.533, -3.986], [9.949, -3.819]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000377]
    walkers:
      - {start: [5.936, -0.827], goal: [11.443, -3.627], via: [[5.708, -3.529]], aggressive: false, speed: 0.346}
  - name: test_000378_straight_mixed
    group: straight
    path: {type: straight, length: 13.399}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [30000000378]
    static_positions: [[9.489, -0.107], [6.869, -2.449], [3.573, 0.028]]
    start_offset: [-0.103, 0.069]
    walkers:
      - {start: [13.782, -1.358], goal: [-2.0, -1.358], aggressive: false, speed: 0.707}
  - name: test_000379_straight_standing
    group: straight
    path: {type: straight, length: 9.019}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000379]
    static_positions: [[4.036, -0.991], [6.863, 0.12], [3.459, -0.036], [7.567, -2.404], [5.561, -1.774]]
  - name: test_000380_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.431, 0.0], [4.039, -5.089], [7.569, -3.209], [8.617, -7.069]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000380]
    start_offset: [-0.106, 0.208]
    walkers:
      - {start: [3.456, -1.652], goal: [8.844, -8.562], via: [[3.808, -4.603], [4.592, -4.989], [7.215, -3.592]], aggressive: true, speed: 0.552}
      - {start: [4.078, -3.305], goal: [9.251, -8.451], via: [[4.188, -4.229], [7.407, -3.032], [8.032, -3.962]], aggressive: true, speed: 0.618}
      - {start: [3.32, -0.279], goal: [8.741, -8.59], via: [[3.259, -0.915], [3.721, -4.783], [4.776, -5.013], [7.355, -3.64]], aggressive: false, speed: 0.68}
  - name: test_000381_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.548, 0.0], [2.936, 0.018], [3.321, 0.072], [3.699, 0.161], [4.068, 0.285], [4.423, 0.443], [4.762, 0.633], [5.082, 0.853], [5.381, 1.103], [5.655, 1.379], [5.902, 1.679], [6.12, 2.0], [6.308, 2.341], [6.463, 2.697], [6.584, 3.066], [6.671, 3.445], [6.836, 4.359], [6.921, 4.724], [7.042, 5.079], [7.197, 5.42], [7.386, 5.744], [7.605, 6.047], [7.854, 6.328], [8.129, 6.582], [8.429, 6.808], [8.749, 7.003], [9.087, 7.165], [9.439, 7.293], [9.802, 7.385], [10.173, 7.44], [10.547, 7.459], [12.43, 7.459]]}
    static: 14
    regular: 0
    aggressive: 0
    seeds: [30000000381]
    static_positions: [[3.112, 1.635], [4.545, -1.223], [5.962, -0.374], [4.375, 2.318], [7.063, 0.54], [7.899, 1.93], [5.004, 3.501], [8.245, 3.337], [5.276, 4.462], [8.572, 4.307], [5.822, 6.248], [6.701, 7.298], [9.226, 5.366], [7.858, 8.293]]
  - name: test_000382_circle_crossing
    group: circle
    path: {type: circle, diameter: 6.241, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000382]
    walkers:
      - {start: [-0.812, 3.157], goal: [4.837, 7.793], aggressive: true, speed: 0.996}
      - {start: [5.629, 8.385], goal: [-0.784, 3.123], aggressive: false, speed: 0.962}
      - {start: [-2.73, 2.379], goal: [4.447, 8.268], aggressive: true, speed: 0.954}
      - {start: [-0.184, 2.242], goal: [-1.036, 9.902], aggressive: true, speed: 0.726}
      - {start: [-1.847, 10.91], goal: [-0.874, 2.165], aggressive: true, speed: 0.949}
      - {start: [-0.541, -1.503], goal: [-1.801, 9.817], aggressive: false, speed: 0.894}
  - name: test_000383_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.285, 0.0], [2.653, -0.023], [3.015, -0.091], [3.366, -0.204], [3.7, -0.36], [4.012, -0.556], [4.298, -0.789], [4.553, -1.055], [4.772, -1.352], [4.953, -1.673], [5.093, -2.014], [5.189, -2.37], [5.241, -2.735], [5.371, -4.418], [5.432, -4.81], [5.55, -5.189], [5.723, -5.546], [5.947, -5.874], [6.217, -6.164], [6.528, -6.411], [6.872, -6.609], [7.241, -6.754], [7.628, -6.842], [8.024, -6.872], [9.942, -6.872]]}
    static: 13
    regular: 0
    aggressive: 0
    seeds: [30000000383]
    static_positions: [[5.914, -0.248], [3.527, -2.278], [6.392, -1.212], [6.791, -2.466], [3.801, -3.169], [6.739, -3.302], [3.773, -4.006], [6.864, -4.206], [3.931, -4.956], [4.364, -6.159], [5.285, -7.401], [7.452, -5.23], [6.022, -7.902]]
  - name: test_000384_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.712, 0.0], [3.069, 0.024], [3.419, 0.096], [3.757, 0.215], [4.075, 0.378], [4.369, 0.582], [4.632, 0.824], [6.333, 2.614], [6.606, 2.883], [6.897, 3.132], [7.204, 3.362], [7.526, 3.57], [7.861, 3.756], [8.207, 3.919], [8.564, 4.058], [8.93, 4.172], [9.302, 4.262], [9.68, 4.326], [10.061, 4.365], [10.444, 4.378], [13.077, 4.378]]}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [30000000384]
    static_positions: [[2.771, 1.661], [3.672, -1.495], [5.074, -0.858], [6.061, 0.002], [4.017, 2.537], [6.673, 0.618], [4.631, 3.142], [7.27, 1.432], [5.375, 3.917], [7.924, 1.903], [6.362, 4.8], [7.339, 5.273]]
    start_offset: [-0.138, 0.029]
  - name: test_000385_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.836, 0.0], [2.225, -0.023], [2.609, -0.091], [2.982, -0.204], [3.339, -0.36], [3.676, -0.557], [3.987, -0.792], [4.268, -1.062], [4.515, -1.363], [4.726, -1.691], [4.896, -2.042], [5.025, -2.41], [5.109, -2.791], [5.148, -3.178], [5.141, -3.568], [5.081, -4.342], [5.074, -4.714], [5.111, -5.085], [5.192, -5.448], [5.314, -5.8], [5.477, -6.135], [5.678, -6.448], [5.915, -6.736], [6.184, -6.994], [6.481, -7.218], [6.802, -7.407], [7.143, -7.556], [7.5, -7.664], [7.866, -7.729], [8.238, -7.751], [9.722, -7.751]]}
    static: 2
    regular: 2
    aggressive: 0
    seeds: [30000000385]
    static_positions: [[5.457, -5.878], [5.858, -8.257]]
    crowd_center: [5.788, -3.05]
    crowd_radius: 3.563
    start_offset: [0.477, -0.126]
    walkers:
      - {start: [9.321, -3.688], goal: [6.796, -11.952], aggressive: false, speed: 0.978}
      - {start: [9.739, -2.549], goal: [6.86, -11.971], aggressive: true, speed: 0.972}
      - {start: [8.761, -2.028], goal: [5.82, -11.653], aggressive: false, speed: 0.984}
      - {start: [5.623, -13.826], goal: [8.772, -3.52], aggressive: false, speed: 0.984}
      - {start: [8.627, 1.094], goal: [1.22, -4.876], aggressive: true, speed: 0.953}
      - {start: [0.436, -4.943], goal: [8.351, 1.436], aggressive: false, speed: 0.885}
      - {start: [9.165, 2.505], goal: [0.742, -4.283], aggressive: false, speed: 0.955}
      - {start: [-0.536, -5.816], goal: [8.394, 1.383], aggressive: false, speed: 0.977}
  - name: test_000386_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.3, 0.0], [1.69, 0.022], [2.075, 0.086], [2.45, 0.193], [2.811, 0.341], [3.154, 0.528], [3.474, 0.752], [3.767, 1.009], [4.029, 1.298], [4.258, 1.614], [4.451, 1.953], [4.605, 2.312], [4.718, 2.685], [4.789, 3.069], [4.818, 3.458], [4.844, 3.851], [4.907, 4.24], [5.009, 4.621], [5.146, 4.991], [5.319, 5.345], [5.526, 5.681], [5.764, 5.995], [6.031, 6.285], [6.325, 6.547], [6.644, 6.78], [6.983, 6.98], [7.34, 7.147], [7.712, 7.279], [8.094, 7.373], [8.484, 7.431], [8.878, 7.45], [11.693, 7.45]]}
    static: 0
    regular: 4
    aggressive: 0
    seeds: [30000000386]
    crowd_center: [6.37, 5.367]
    crowd_radius: 3.868
    start_offset: [-0.303, 0.082]
  - name: test_000387_straight_crowd
    group: straight
    path: {type: straight, length: 11.515}
    static: 0
    regular: 2
    aggressive: 1
    seeds: [30000000387]
    crowd_center: [5.315, -0.006]
    crowd_radius: 4.974
    start_offset: [0.391, 0.06]
  - name: test_000388_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.098, 0.0], [6.638, 2.567], [6.755, 6.129]]}
    static: 4
    regular: 3
    aggressive: 3
    seeds: [30000000388]
    static_positions: [[5.307, -1.7], [6.23, -1.155], [2.534, -1.852], [3.382, -2.509]]
    crowd_center: [4.709, -0.248]
    crowd_radius: 4.948
    walkers:
      - {start: [4.068, -0.144], goal: [-2.0, -0.16], aggressive: true, speed: 0.867}
  - name: test_000389_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 7.494, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000389]
    start_offset: [-0.493, 0.405]
    walkers:
      - {start: [1.743, 7.268], goal: [-1.994, -0.236], via: [[2.555, 6.732], [3.205, 6.021], [3.664, 5.164], [3.901, 4.22], [3.899, 3.257], [3.658, 2.315], [3.195, 1.459], [2.542, 0.751], [1.728, 0.219], [0.808, -0.099]], aggressive: false, speed: 0.999}
      - {start: [1.837, 8.188], goal: [-1.971, -1.113], via: [[2.901, 7.58], [3.741, 6.765], [4.382, 5.721], [4.739, 4.548], [4.788, 3.324], [4.544, 2.18], [4.0, 1.082], [3.196, 0.157], [2.184, -0.535], [1.085, -0.935]], aggressive: false, speed: 0.999}
      - {start: [2.289, 8.95], goal: [-1.948, -1.99], via: [[3.53, 8.201], [4.542, 7.164], [5.259, 5.904], [5.618, 4.606], [5.653, 3.157], [5.32, 1.746], [4.7, 0.551], [3.738, -0.534], [2.534, -1.34], [1.266, -1.794]], aggressive: false, speed: 0.999}
  - name: test_000390_circle_head_on
    group: circle
    path: {type: circle, diameter: 8.037, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000390]
    walkers:
      - {start: [-3.214, -6.961], goal: [-1.991, 0.389], via: [[-2.392, -7.66], [-1.423, -8.137], [-0.367, -8.36], [0.712, -8.317], [1.747, -8.01], [2.674, -7.459], [3.438, -6.696], [3.991, -5.768], [4.298, -4.734], [4.342, -3.655], [4.12, -2.599], [3.644, -1.629], [2.945, -0.807], [2.065, -0.181], [1.059, 0.209], [0.004, 0.34]], aggressive: false, speed: 0.877}
      - {start: [3.462, -5.21], goal: [-2.008, -0.306], via: [[3.646, -4.355], [3.622, -3.482], [3.391, -2.639], [2.968, -1.874], [2.362, -1.22], [1.631, -0.741], [0.808, -0.448]], aggressive: false, speed: 0.66}
  - name: test_000391_circle_along
    group: circle
    path: {type: circle, diameter: 5.944, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000391]
    start_offset: [0.032, -0.365]
    walkers:
      - {start: [2.81, -2.615], goal: [1.504, -0.087], via: [[2.772, -3.555], [2.428, -4.431], [1.816, -5.146], [1.004, -5.622], [0.08, -5.805], [-0.852, -5.675], [-1.698, -5.241], [-2.348, -4.559], [-2.738, -3.703], [-2.826, -2.765], [-2.602, -1.851], [-2.091, -1.061], [-1.349, -0.481], [-0.459, -0.177]], aggressive: false, speed: 0.605}
      - {start: [2.711, -4.287], goal: [1.498, 0.092], via: [[2.163, -5.068], [1.4, -5.639], [0.496, -5.944], [-0.455, -5.95], [-1.363, -5.658], [-2.135, -5.097], [-2.691, -4.326], [-2.979, -3.417], [-2.969, -2.463], [-2.663, -1.562], [-2.088, -0.801], [-1.305, -0.257], [-0.391, 0.016]], aggressive: false, speed: 0.614}
  - name: test_000392_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.14, 0.0], [5.779, 3.566]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000392]
    start_offset: [0.341, 0.206]
    walkers:
      - {start: [3.829, 0.942], goal: [6.666, 4.776], aggressive: false, speed: 0.634}
  - name: test_000393_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.313, 0.0], [2.693, 0.027], [3.065, 0.106], [3.423, 0.237], [3.759, 0.416], [4.066, 0.64], [4.339, 0.905], [4.573, 1.206], [4.762, 1.536], [4.904, 1.889], [4.994, 2.259], [5.032, 2.638], [5.067, 3.004], [5.149, 3.363], [5.275, 3.708], [5.445, 4.034], [5.655, 4.336], [5.902, 4.609], [6.182, 4.847], [6.49, 5.048], [6.821, 5.208], [7.17, 5.324], [7.531, 5.394], [7.899, 5.418], [9.14, 5.418]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000393]
    static_positions: [[2.993, 1.752], [5.697, 0.066], [6.499, 1.878], [3.501, 2.764], [6.686, 2.833], [3.961, 4.448], [4.806, 5.718], [7.216, 3.659]]
    start_offset: [0.091, 0.189]
  - name: test_000394_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.67, 0.0], [3.058, -0.02], [3.442, -0.082], [3.818, -0.183], [4.18, -0.323], [4.526, -0.501], [4.851, -0.714], [5.152, -0.959], [5.426, -1.236], [5.669, -1.539], [5.878, -1.867], [6.21, -2.45], [6.411, -2.764], [6.644, -3.055], [6.906, -3.32], [7.195, -3.556], [7.507, -3.76], [7.839, -3.931], [8.186, -4.065], [8.546, -4.162], [8.915, -4.221], [9.287, -4.241], [11.041, -4.241]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000394]
    start_offset: [0.264, -0.496]
    walkers:
      - {start: [4.467, -0.676], goal: [12.541, -4.419], via: [[5.181, -1.242], [5.732, -1.972], [6.22, -2.795], [6.896, -3.542], [7.743, -4.079], [8.695, -4.366]], aggressive: false, speed: 0.542}
      - {start: [2.642, 0.131], goal: [12.541, -4.109], via: [[3.626, 0.005], [4.545, -0.362], [5.345, -0.966], [5.956, -1.746], [6.446, -2.574], [7.05, -3.267], [7.831, -3.778], [8.709, -4.054]], aggressive: false, speed: 0.431}
  - name: test_000395_circle_corridor
    group: circle
    path: {type: circle, diameter: 8.194, clockwise: false}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000395]
    static_positions: [[-2.097, 5.931], [-4.681, 6.891], [-2.551, 5.187], [-5.273, 5.403], [-2.761, 4.333], [-5.454, 3.609], [-2.631, 3.384], [-5.166, 1.974]]
  - name: test_000396_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.622, 0.0], [6.844, -3.894]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000396]
    start_offset: [-0.215, -0.464]
    walkers:
      - {start: [3.077, -0.568], goal: [7.873, -4.991], aggressive: false, speed: 0.347}
      - {start: [4.926, -2.312], goal: [7.853, -5.012], aggressive: false, speed: 0.642}
      - {start: [3.885, -0.839], goal: [8.109, -4.735], aggressive: true, speed: 0.483}
  - name: test_000397_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.8, 0.0], [3.18, 0.021], [3.555, 0.083], [3.921, 0.187], [4.273, 0.33], [4.608, 0.511], [4.92, 0.727], [5.207, 0.977], [5.465, 1.257], [5.69, 1.563], [5.881, 1.892], [6.034, 2.24], [6.148, 2.603], [6.221, 2.976], [6.253, 3.355], [6.318, 5.628], [6.346, 6.024], [6.408, 6.416], [6.503, 6.801], [6.631, 7.176], [6.791, 7.539], [6.981, 7.887], [7.2, 8.218], [7.447, 8.529], [7.719, 8.817], [8.015, 9.081], [8.333, 9.319], [8.67, 9.528], [9.023, 9.708], [9.39, 9.858], [9.769, 9.975], [10.157, 10.059], [10.55, 10.11], [10.947, 10.127], [13.208, 10.127]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000397]
    static_positions: [[2.732, 2.404]]
  - name: test_000398_circle_groups
    group: circle
    path: {type: circle, diameter: 8.395, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000398]
    static_positions: [[-1.556, -2.624], [-2.271, -1.746]]
  - name: test_000399_circle_corridor
    group: circle
    path: {type: circle, diameter: 6.15, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000399]
    static_positions: [[1.633, -7.161], [0.365, -4.73], [0.343, -7.477], [-0.81, -7.395], [-0.578, -4.699], [-1.985, -7.006]]
  - name: test_000400_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.587, 0.0], [5.16, 5.378]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000400]
    walkers:
      - {start: [2.963, -0.158], goal: [5.476, 6.853], via: [[3.91, -0.158], [4.774, 0.262]], aggressive: false, speed: 0.522}
  - name: test_000401_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.845, 4.816], [4.475, 7.128]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000401]
    static_positions: [[5.305, 2.86], [6.073, 3.724], [0.993, 3.279], [1.365, 2.181]]
  - name: test_000402_straight_standing
    group: straight
    path: {type: straight, length: 5.038}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [30000000402]
    static_positions: [[2.073, -1.633]]
  - name: test_000403_straight_groups
    group: straight
    path: {type: straight, length: 7.408}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000403]
    static_positions: [[3.783, -1.171], [3.051, -0.287], [2.726, -1.245], [5.537, 1.205], [6.407, 1.883], [5.5, 2.535], [4.901, 1.924]]
  - name: test_000404_circle_corridor
    group: circle
    path: {type: circle, diameter: 9.604, clockwise: false}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [30000000404]
    static_positions: [[0.193, 8.218], [-0.456, 11.036], [-0.628, 8.141], [-2.034, 10.664], [-1.533, 7.769], [-3.582, 9.82], [-2.349, 7.214], [-4.846, 8.748], [-2.937, 6.443], [-5.678, 7.144]]
    walkers:
      - {start: [-4.613, 5.908], goal: [-1.501, 0.026], via: [[-4.284, 6.838], [-3.771, 7.679], [-3.095, 8.397], [-2.285, 8.959], [-1.376, 9.342], [-0.408, 9.528], [0.578, 9.51], [1.539, 9.289], [2.433, 8.874], [3.223, 8.283], [3.872, 7.541], [4.355, 6.682], [4.65, 5.741], [4.743, 4.759], [4.632, 3.779], [4.32, 2.844], [3.822, 1.993], [3.159, 1.264], [2.359, 0.687], [1.457, 0.288], [0.493, 0.084]], aggressive: false, speed: 0.641}
  - name: test_000405_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.276, 0.0], [7.011, 2.612], [12.099, 2.323]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [30000000405]
    static_positions: [[2.155, 0.964], [7.755, 5.055], [9.733, 1.548], [8.572, 3.949], [8.942, 1.134], [9.623, 3.735], [10.674, 3.756], [11.013, 1.078]]
  - name: test_000406_straight_crossing
    group: straight
    path: {type: straight, length: 8.222}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000406]
    walkers:
      - {start: [5.831, 4.423], goal: [5.666, -4.418], aggressive: false, speed: 0.751}
      - {start: [5.383, -5.351], goal: [5.566, 4.428], aggressive: false, speed: 0.956}
      - {start: [4.146, 4.623], goal: [6.17, -4.745], aggressive: false, speed: 0.713}
      - {start: [7.05, -5.676], goal: [4.796, 4.764], aggressive: true, speed: 0.946}
  - name: test_000407_circle_head_on
    group: circle
    path: {type: circle, diameter: 4.869, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000407]
    walkers:
      - {start: [0.844, -4.459], goal: [-2.008, -0.156], via: [[1.558, -3.978], [2.032, -3.26], [2.194, -2.415], [2.01, -1.554], [1.516, -0.849], [0.789, -0.388], [-0.079, -0.236]], aggressive: false, speed: 0.795}
  - name: test_000408_circle_head_on
    group: circle
    path: {type: circle, diameter: 6.88, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000408]
    walkers:
      - {start: [-2.969, -1.556], goal: [-1.997, 0.135], via: [[-3.374, -2.448], [-3.516, -3.412], [-3.387, -4.382], [-2.996, -5.279], [-2.374, -6.034], [-1.567, -6.589], [-0.642, -6.897], [0.335, -6.94], [1.287, -6.712], [2.139, -6.23], [2.826, -5.533], [3.292, -4.677], [3.505, -3.721], [3.446, -2.744], [3.121, -1.821], [2.555, -1.023], [1.793, -0.415], [0.889, -0.038]], aggressive: true, speed: 0.99}
  - name: test_000409_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.81, 0.0], [6.644, -4.058], [6.519, -9.935], [8.89, -12.47]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000409]
    walkers:
      - {start: [5.121, -1.877], goal: [9.915, -13.565], via: [[6.225, -3.457], [6.639, -4.296], [6.537, -9.114], [6.624, -10.045]], aggressive: false, speed: 0.479}
  - name: test_000410_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.643, 0.0], [4.037, 4.138], [6.842, 6.101]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000410]
    static_positions: [[1.645, 2.169], [4.905, 1.772]]
    walkers:
      - {start: [10.575, 9.1], goal: [-2.0, 0.317], via: [[4.317, 4.721], [3.611, 3.867], [2.423, 0.315]], aggressive: false, speed: 0.819}
      - {start: [7.725, 0.619], goal: [0.534, 6.674], aggressive: false, speed: 0.75}
  - name: test_000411_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.309, 0.0], [6.607, 3.274], [8.789, -0.8], [13.989, -2.307]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000411]
    static_positions: [[4.289, 2.32], [12.59, -2.08], [6.447, 0.533], [9.828, 1.202]]
  - name: test_000412_circle_corridor
    group: circle
    path: {type: circle, diameter: 9.195, clockwise: true}
    static: 13
    regular: 0
    aggressive: 0
    seeds: [30000000412]
    static_positions: [[2.399, 0.894], [1.707, -1.818], [3.702, 0.112], [2.271, -2.348], [4.779, -0.873], [5.285, -2.082], [3.024, -3.593], [5.727, -3.297], [3.252, -4.32], [5.914, -4.786], [3.127, -5.096], [5.693, -6.281], [3.031, -5.853]]
  - name: test_000413_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.646, 0.0], [4.112, 4.509]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000413]
    static_positions: [[5.71, 2.307], [3.398, 2.438], [3.696, 3.382], [2.206, 3.502], [2.159, 2.409], [1.151, 2.451]]
    start_offset: [0.179, -0.466]
  - name: test_000414_straight_mixed
    group: straight
    path: {type: straight, length: 10.241}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000414]
    static_positions: [[4.588, 1.619], [2.781, -0.029], [6.629, -0.062], [3.233, -2.401], [8.403, -1.911], [9.028, -0.035]]
  - name: test_000415_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.689, 0.0], [2.077, -0.02], [2.462, -0.079], [2.839, -0.176], [3.205, -0.312], [3.554, -0.483], [3.885, -0.689], [4.193, -0.928], [5.8, -2.309], [6.097, -2.542], [6.414, -2.748], [6.747, -2.925], [7.095, -3.072], [7.455, -3.187], [7.823, -3.27], [8.197, -3.32], [8.575, -3.337], [10.137, -3.337]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000415]
    walkers:
      - {start: [8.067, -0.062], goal: [6.756, -6.3], aggressive: false, speed: 0.912}
      - {start: [6.551, -7.369], goal: [8.087, -0.067], aggressive: false, speed: 0.87}
      - {start: [8.332, 2.105], goal: [6.572, -6.262], aggressive: false, speed: 0.82}
      - {start: [9.149, 3.045], goal: [7.165, -6.387], aggressive: false, speed: 0.855}
      - {start: [9.737, 4.033], goal: [7.53, -6.463], aggressive: true, speed: 0.886}
  - name: test_000416_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.99, 5.394], [-3.72, 4.717], [-6.081, 3.369]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000416]
    start_offset: [-0.5, -0.201]
    walkers:
      - {start: [3.229, -0.083], goal: [-7.425, 2.698], via: [[4.009, 0.214], [2.318, 4.752], [1.702, 5.444], [-3.107, 4.874], [-4.061, 4.618]], aggressive: false, speed: 0.351}
      - {start: [3.116, 2.709], goal: [-7.442, 2.728], via: [[2.426, 4.561], [1.893, 5.501], [-3.013, 4.919], [-4.01, 4.687]], aggressive: true, speed: 0.59}
  - name: test_000417_straight_head_on
    group: straight
    path: {type: straight, length: 7.411}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000417]
    start_offset: [-0.181, 0.298]
    walkers:
      - {start: [9.71, 0.14], goal: [-2.0, 0.14], aggressive: false, speed: 0.899}
      - {start: [8.046, -0.342], goal: [-2.0, -0.342], aggressive: false, speed: 0.633}
  - name: test_000418_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.588, 0.0], [1.961, -0.014], [2.332, -0.054], [2.7, -0.121], [3.061, -0.215], [3.415, -0.335], [3.759, -0.48], [4.091, -0.649], [4.411, -0.842], [4.716, -1.058], [5.004, -1.295], [5.274, -1.553], [5.839, -2.13], [6.099, -2.374], [6.38, -2.594], [6.679, -2.788], [6.994, -2.955], [7.323, -3.094], [7.663, -3.203], [8.011, -3.281], [8.365, -3.328], [8.721, -3.344], [11.261, -3.344]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000418]
    start_offset: [-0.054, -0.412]
    walkers:
      - {start: [6.119, -2.125], goal: [12.761, -3.149], via: [[6.794, -2.627], [7.554, -2.963], [8.378, -3.13]], aggressive: true, speed: 0.579}
      - {start: [3.498, -0.123], goal: [12.761, -3.113], via: [[4.372, -0.549], [5.157, -1.127], [6.509, -2.402], [7.274, -2.823], [8.113, -3.062]], aggressive: true, speed: 0.44}
      - {start: [4.469, -0.919], goal: [12.761, -3.373], via: [[6.513, -2.715], [7.329, -3.123], [8.217, -3.338]], aggressive: false, speed: 0.327}
  - name: test_000419_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.643, 0.0], [2.009, 0.022], [2.37, 0.087], [2.721, 0.195], [3.056, 0.344], [3.371, 0.531], [3.661, 0.755], [3.923, 1.012], [4.153, 1.298], [5.657, 3.423], [5.88, 3.705], [6.133, 3.963], [6.411, 4.192], [6.711, 4.39], [7.032, 4.556], [7.367, 4.687], [7.715, 4.781], [8.071, 4.838], [8.431, 4.857], [10.879, 4.857]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000419]
    crowd_center: [4.832, 3.602]
    crowd_radius: 4.503
  - name: test_000420_straight_head_on_group
    group: straight
    path: {type: straight, length: 10.959}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000420]
    walkers:
      - {start: [12.6, -0.264], goal: [-2.0, -0.264], aggressive: false, speed: 0.991}
      - {start: [12.653, -1.251], goal: [-2.0, -1.251], aggressive: true, speed: 0.991}
      - {start: [12.736, -2.238], goal: [-2.0, -2.238], aggressive: false, speed: 0.991}
  - name: test_000421_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.365, 0.0], [1.75, -0.021], [2.13, -0.084], [2.502, -0.188], [2.859, -0.332], [3.199, -0.513], [3.517, -0.731], [3.81, -0.983], [4.073, -1.264], [4.304, -1.573], [4.501, -1.905], [4.659, -2.256], [4.779, -2.623], [4.858, -3.0], [4.895, -3.384], [5.021, -6.342], [5.056, -6.721], [5.13, -7.095], [5.242, -7.459], [5.39, -7.81], [5.573, -8.145], [5.789, -8.458], [6.035, -8.749], [6.31, -9.012], [6.611, -9.247], [6.934, -9.449], [7.275, -9.618], [7.632, -9.751], [8.001, -9.847], [8.378, -9.905], [8.758, -9.924], [11.289, -9.924]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000421]
    static_positions: [[6.284, -4.651], [7.467, -4.725], [7.921, -6.578], [7.238, -7.498]]
    walkers:
      - {start: [5.436, -7.135], goal: [-2.0, 0.281], via: [[5.299, -6.244], [5.171, -3.33], [4.975, -2.317], [4.504, -1.371], [3.81, -0.612], [2.924, -0.058], [1.924, 0.235]], aggressive: true, speed: 0.862}
  - name: test_000422_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.197, 0.0], [4.129, -3.855], [1.312, -3.673]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000422]
    start_offset: [0.062, -0.324]
  - name: test_000423_circle_groups
    group: circle
    path: {type: circle, diameter: 7.512, clockwise: false}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000423]
    static_positions: [[-0.985, 5.922], [0.124, 5.503], [0.476, 6.615], [-0.512, 6.926]]
  - name: test_000424_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.639, 0.0], [5.433, 3.816], [3.283, 7.149], [3.29, 12.851]]}
    static: 4
    regular: 1
    aggressive: 1
    seeds: [30000000424]
    static_positions: [[1.081, 1.388], [1.497, -1.446], [2.018, 1.297], [4.333, 8.357]]
    crowd_center: [4.291, 4.146]
    crowd_radius: 3.605
  - name: test_000425_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.783, 0.0], [5.776, -3.209], [11.602, -4.239]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000425]
    walkers:
      - {start: [9.24, -0.552], goal: [6.113, -6.72], aggressive: false, speed: 0.716}
      - {start: [5.266, -7.272], goal: [8.789, -0.323], aggressive: true, speed: 0.914}
      - {start: [9.745, 1.154], goal: [5.827, -6.575], aggressive: false, speed: 0.702}
      - {start: [8.251, -1.362], goal: [2.062, -4.25], aggressive: false, speed: 0.983}
      - {start: [0.988, -4.501], goal: [8.155, -1.156], aggressive: false, speed: 0.762}
      - {start: [10.037, -0.084], goal: [1.892, -3.885], aggressive: true, speed: 0.817}
  - name: test_000426_straight_crowd
    group: straight
    path: {type: straight, length: 8.447}
    static: 0
    regular: 5
    aggressive: 1
    seeds: [30000000426]
    crowd_center: [4.719, 0.05]
    crowd_radius: 4.55
    start_offset: [0.074, 0.392]
  - name: test_000427_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.323, 0.0], [3.54, -3.923]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000427]
    walkers:
      - {start: [2.711, -7.795], goal: [-2.0, -0.055], via: [[4.195, -0.361]], aggressive: true, speed: 0.627}
  - name: test_000428_straight_mixed
    group: straight
    path: {type: straight, length: 12.47}
    static: 0
    regular: 1
    aggressive: 2
    seeds: [30000000428]
    crowd_center: [6.223, 0.605]
    crowd_radius: 3.78
    start_offset: [-0.075, -0.233]
    walkers:
      - {start: [4.991, -0.133], goal: [13.97, -0.133], aggressive: false, speed: 0.634}
      - {start: [6.455, 0.225], goal: [13.97, 0.225], aggressive: false, speed: 0.448}
      - {start: [4.137, 0.196], goal: [13.97, 0.196], aggressive: true, speed: 0.605}
  - name: test_000429_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.145, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000429]
    walkers:
      - {start: [-1.854, 2.829], goal: [-2.001, -0.029], via: [[-1.294, 3.601], [-0.441, 4.026], [0.513, 4.009], [1.35, 3.552], [1.882, 2.76], [1.987, 1.812], [1.641, 0.922], [0.923, 0.294], [-0.011, 0.067]], aggressive: true, speed: 0.86}
      - {start: [2.186, 1.503], goal: [1.489, -0.261], via: [[2.204, 2.566], [1.734, 3.519], [0.881, 4.152], [-0.167, 4.325], [-1.179, 4.0], [-1.931, 3.248], [-2.253, 2.253], [-2.085, 1.203], [-1.457, 0.346], [-0.506, -0.129]], aggressive: false, speed: 0.302}
      - {start: [-0.43, 4.023], goal: [1.502, 0.001], via: [[-1.243, 3.635], [-1.804, 2.93], [-1.998, 2.042], [-1.78, 1.167], [-1.201, 0.477], [-0.377, 0.11]], aggressive: true, speed: 0.39}
  - name: test_000430_straight_crowd
    group: straight
    path: {type: straight, length: 14.691}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000430]
    crowd_center: [6.299, -0.339]
    crowd_radius: 4.406
    start_offset: [0.008, 0.409]
  - name: test_000431_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.034, 0.0], [6.826, -3.103], [10.484, -1.041], [14.067, -1.012]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000431]
    start_offset: [-0.219, 0.042]
    walkers:
      - {start: [19.119, -1.173], goal: [-2.0, -0.202], via: [[10.489, -1.246], [7.239, -3.102], [6.271, -2.788], [4.346, -0.648], [3.756, -0.202]], aggressive: true, speed: 0.658}
      - {start: [19.065, -2.123], goal: [-2.0, -1.151], via: [[11.078, -2.187], [8.079, -3.718], [5.827, -3.713], [3.823, -1.487]], aggressive: true, speed: 0.658}
      - {start: [4.377, -0.565], goal: [15.568, -1.123], via: [[6.353, -2.761], [7.252, -3.004], [10.647, -1.163]], aggressive: true, speed: 0.462}
  - name: test_000432_straight_corridor
    group: straight
    path: {type: straight, length: 14.907}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [30000000432]
    static_positions: [[5.33, 1.34], [5.837, -1.375], [6.235, 1.481], [6.816, -1.381], [7.352, 1.422], [7.759, -1.513], [8.526, -1.432]]
    start_offset: [-0.441, 0.445]
  - name: test_000433_circle_corridor
    group: circle
    path: {type: circle, diameter: 7.181, clockwise: false}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [30000000433]
    static_positions: [[1.804, 2.464], [4.773, 1.634], [5.122, 2.992], [2.037, 3.749], [5.069, 4.745], [4.5, 6.227], [1.634, 4.974], [3.353, 7.283], [2.024, 8.303]]
  - name: test_000434_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.096, 0.0], [4.341, -5.508], [2.222, -8.476], [-1.747, -8.11]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000434]
    start_offset: [-0.348, -0.271]
    walkers:
      - {start: [-4.799, -7.428], goal: [-2.0, -0.399], via: [[1.965, -8.052], [3.957, -5.341], [4.601, -0.675]], aggressive: true, speed: 0.961}
      - {start: [-0.78, -8.125], goal: [-2.0, -0.074], via: [[2.092, -8.389], [4.28, -5.407], [4.933, -0.646], [4.728, -0.074]], aggressive: false, speed: 0.811}
      - {start: [-6.19, -8.007], goal: [-2.0, 0.305], via: [[1.656, -8.73], [2.744, -8.27], [4.461, -5.865], [4.748, -4.788], [5.283, -0.885], [4.894, 0.305]], aggressive: true, speed: 0.923}
  - name: test_000435_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.93, 0.0], [7.652, -2.129]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000435]
    walkers:
      - {start: [5.893, -0.807], goal: [9.09, -2.636], aggressive: true, speed: 0.625}
      - {start: [4.957, -0.898], goal: [8.82, -3.108], aggressive: false, speed: 0.474}
  - name: test_000436_circle_head_on
    group: circle
    path: {type: circle, diameter: 5.766, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000436]
    walkers:
      - {start: [-2.721, -4.417], goal: [-1.99, 0.31], via: [[-2.095, -5.2], [-1.237, -5.75], [-0.248, -5.996], [0.768, -5.911], [1.687, -5.511], [2.443, -4.828], [2.94, -3.938], [3.123, -2.952], [2.978, -1.943], [2.517, -1.034], [1.788, -0.322], [0.884, 0.113]], aggressive: false, speed: 0.858}
  - name: test_000437_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.761, 0.0], [3.15, 0.022], [3.534, 0.087], [3.908, 0.195], [4.268, 0.345], [4.609, 0.534], [4.927, 0.76], [5.217, 1.02], [5.476, 1.311], [6.7, 2.853], [6.955, 3.148], [7.233, 3.422], [7.532, 3.671], [7.851, 3.896], [8.188, 4.094], [8.539, 4.263], [8.903, 4.404], [9.277, 4.514], [9.659, 4.593], [10.046, 4.641], [10.436, 4.657], [11.842, 4.657]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000437]
    static_positions: [[5.887, 3.48], [7.062, 3.328], [6.529, 4.406], [5.599, -0.106], [6.19, 0.77]]
    start_offset: [0.254, 0.168]
  - name: test_000438_circle_crossing
    group: circle
    path: {type: circle, diameter: 5.069, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000438]
    walkers:
      - {start: [5.546, -2.347], goal: [-0.47, -2.721], aggressive: true, speed: 0.882}
      - {start: [-1.169, -2.018], goal: [5.5, -1.603], aggressive: false, speed: 0.924}
      - {start: [6.867, -2.512], goal: [-0.455, -2.967], aggressive: false, speed: 0.729}
      - {start: [-3.379, -8.502], goal: [1.794, -1.237], aggressive: true, speed: 0.926}
      - {start: [-3.843, -9.4], goal: [1.911, -1.32], aggressive: false, speed: 0.713}
      - {start: [-4.419, -10.217], goal: [1.914, -1.322], aggressive: true, speed: 0.978}
      - {start: [3.967, 0.9], goal: [-2.947, -8.81], aggressive: true, speed: 0.815}
  - name: test_000439_straight_head_on
    group: straight
    path: {type: straight, length: 11.041}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000439]
    walkers:
      - {start: [9.639, 0.229], goal: [-2.0, 0.229], aggressive: true, speed: 0.97}
      - {start: [15.981, -0.054], goal: [-2.0, -0.054], aggressive: false, speed: 0.764}
  - name: test_000440_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.089, 0.0], [6.783, 3.421], [3.406, 5.564], [0.039, 5.917]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000440]
    static_positions: [[3.364, 2.175], [5.736, 0.513], [4.133, 2.845], [6.524, 1.277], [6.044, 5.613]]
    start_offset: [0.054, 0.09]
    walkers:
      - {start: [4.787, 4.706], goal: [-1.5, -0.015], via: [[6.463, 3.642], [6.297, 2.95], [3.384, 0.252], [2.47, -0.015]], aggressive: false, speed: 0.808}
  - name: test_000441_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.97, 0.0], [3.354, -0.013], [3.737, -0.054], [4.115, -0.121], [4.488, -0.214], [4.854, -0.333], [5.21, -0.477], [5.556, -0.646], [5.888, -0.839], [6.207, -1.054], [6.509, -1.291], [6.795, -1.549], [7.061, -1.826], [7.308, -2.121], [7.533, -2.433], [7.736, -2.759], [7.916, -3.099], [8.071, -3.451], [8.202, -3.813], [8.307, -4.183], [8.385, -4.559], [8.438, -4.94], [8.463, -5.324], [8.462, -5.708], [8.434, -6.091], [8.233, -7.933], [8.207, -8.326], [8.213, -8.72], [8.253, -9.112], [8.326, -9.5], [8.431, -9.88], [8.567, -10.249], [8.734, -10.607], [8.93, -10.948], [9.155, -11.272], [9.405, -11.577], [9.68, -11.859], [9.978, -12.117], [10.297, -12.349], [10.634, -12.554], [10.987, -12.729], [11.353, -12.875], [11.73, -12.989], [12.116, -13.071], [12.507, -13.12], [12.901, -13.137], [14.659, -13.137]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000441]
    walkers:
      - {start: [8.053, -2.555], goal: [-2.0, 0.38], via: [[7.458, -1.708], [6.711, -0.967], [5.858, -0.382], [4.919, 0.044], [3.911, 0.301]], aggressive: false, speed: 0.618}
      - {start: [8.876, -2.256], goal: [-2.0, 1.243], via: [[8.188, -1.237], [7.369, -0.394], [6.364, 0.322], [5.278, 0.832], [4.117, 1.141]], aggressive: true, speed: 0.618}
  - name: test_000442_circle_head_on
    group: circle
    path: {type: circle, diameter: 8.125, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000442]
    start_offset: [0.361, -0.144]
    walkers:
      - {start: [4.244, -3.411], goal: [-1.994, 0.28], via: [[3.973, -2.434], [3.473, -1.539], [2.776, -0.788], [1.92, -0.223], [0.955, 0.123]], aggressive: false, speed: 0.775}
      - {start: [-3.787, -2.827], goal: [-2.001, -0.029], via: [[-3.972, -3.763], [-3.929, -4.715], [-3.662, -5.63], [-3.185, -6.455], [-2.526, -7.144], [-1.717, -7.657], [-0.814, -7.962], [0.136, -8.044], [1.078, -7.897], [1.958, -7.531], [2.726, -6.967], [3.338, -6.236], [3.759, -5.381], [3.965, -4.45], [3.943, -3.493], [3.694, -2.572], [3.234, -1.737], [2.589, -1.035], [1.796, -0.507], [0.9, -0.182]], aggressive: false, speed: 0.666}
      - {start: [-3.655, -5.188], goal: [-2.005, -0.188], via: [[-3.273, -6.041], [-2.694, -6.777], [-1.955, -7.35], [-1.098, -7.726], [-0.176, -7.883], [0.757, -7.811], [1.645, -7.516], [2.434, -7.013], [3.077, -6.334], [3.537, -5.519], [3.784, -4.617], [3.806, -3.681], [3.599, -2.769], [3.177, -1.934], [2.566, -1.226], [1.8, -0.688], [0.927, -0.352]], aggressive: false, speed: 0.69}
  - name: test_000443_straight_corridor
    group: straight
    path: {type: straight, length: 12.702}
    static: 14
    regular: 0
    aggressive: 0
    seeds: [30000000443]
    static_positions: [[2.064, 1.424], [2.362, -1.428], [2.916, 1.536], [3.536, -1.456], [3.881, 1.557], [4.382, -1.584], [4.914, 1.584], [5.241, -1.563], [5.73, 1.52], [6.285, -1.475], [6.828, 1.574], [7.217, -1.457], [7.804, 1.554], [8.254, -1.45]]
    start_offset: [0.477, -0.07]
  - name: test_000444_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.789, 0.0], [3.173, -0.014], [3.556, -0.056], [3.934, -0.125], [4.306, -0.221], [4.67, -0.345], [5.025, -0.494], [5.367, -0.668], [5.696, -0.867], [6.01, -1.089], [6.307, -1.334], [6.586, -1.599], [6.844, -1.883], [7.082, -2.186], [7.296, -2.505], [7.487, -2.839], [7.654, -3.185], [7.795, -3.543], [7.909, -3.91], [8.38, -5.634], [8.495, -6.006], [8.636, -6.37], [8.801, -6.723], [8.99, -7.064], [9.203, -7.391], [9.437, -7.702], [9.691, -7.997], [9.966, -8.274], [10.259, -8.531], [10.569, -8.768], [10.894, -8.983], [11.233, -9.175], [11.585, -9.343], [11.947, -9.486], [12.318, -9.605], [12.697, -9.698], [13.081, -9.764], [13.469, -9.804], [13.858, -9.818], [15.968, -9.818]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000444]
    start_offset: [-0.281, -0.181]
    walkers:
      - {start: [14.384, -7.561], goal: [7.627, -11.206], aggressive: false, speed: 0.704}
      - {start: [6.456, -10.623], goal: [13.877, -6.62], aggressive: false, speed: 0.902}
      - {start: [15.437, -6.337], goal: [7.352, -10.697], aggressive: false, speed: 0.885}
      - {start: [5.516, -12.057], goal: [14.264, -7.339], aggressive: true, speed: 0.823}
      - {start: [16.635, -5.382], goal: [7.223, -10.458], aggressive: false, speed: 0.747}
      - {start: [3.937, -12.305], goal: [14.012, -6.871], aggressive: false, speed: 0.964}
      - {start: [18.007, -4.749], goal: [7.268, -10.541], aggressive: true, speed: 0.785}
      - {start: [18.845, -4.714], goal: [7.443, -10.864], aggressive: true, speed: 0.869}
  - name: test_000445_circle_along
    group: circle
    path: {type: circle, diameter: 8.527, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000445]
    walkers:
      - {start: [3.085, 1.129], goal: [1.496, -0.17], via: [[3.728, 1.931], [4.168, 2.86], [4.38, 3.866], [4.352, 4.894], [4.087, 5.887], [3.598, 6.792], [2.913, 7.558], [2.069, 8.144], [1.111, 8.518], [0.093, 8.66], [-0.93, 8.562], [-1.903, 8.228], [-2.771, 7.678], [-3.488, 6.941], [-4.015, 6.058], [-4.322, 5.077], [-4.392, 4.052], [-4.223, 3.038], [-3.823, 2.091], [-3.214, 1.262], [-2.43, 0.598], [-1.512, 0.134], [-0.512, -0.104]], aggressive: false, speed: 0.585}
      - {start: [3.546, 2.229], goal: [1.504, 0.139], via: [[3.92, 3.102], [4.082, 4.037], [4.025, 4.984], [3.75, 5.892], [3.274, 6.713], [2.621, 7.402], [1.827, 7.922], [0.934, 8.244], [-0.008, 8.353], [-0.951, 8.241], [-1.85, 7.911], [-2.641, 7.386], [-3.289, 6.693], [-3.761, 5.869], [-4.029, 4.959], [-4.081, 4.012], [-3.913, 3.078], [-3.534, 2.207], [-2.965, 1.448], [-2.236, 0.841], [-1.387, 0.417], [-0.463, 0.201]], aggressive: false, speed: 0.439}
      - {start: [4.074, 3.092], goal: [1.5, -0.012], via: [[4.234, 4.061], [4.167, 5.042], [3.876, 5.98], [3.377, 6.827], [2.696, 7.535], [1.87, 8.068], [0.944, 8.397], [-0.034, 8.503], [-1.009, 8.381], [-1.93, 8.039], [-2.748, 7.493], [-3.418, 6.773], [-3.904, 5.918], [-4.18, 4.975], [-4.231, 3.993], [-4.055, 3.026], [-3.661, 2.126], [-3.07, 1.34], [-2.314, 0.712], [-1.434, 0.274], [-0.477, 0.051]], aggressive: true, speed: 0.521}
  - name: test_000446_straight_mixed
    group: straight
    path: {type: straight, length: 5.143}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000446]
    static_positions: [[2.04, 2.175], [3.847, -1.677], [2.396, 0.934], [3.591, 0.536], [2.671, 2.788], [3.285, 1.912]]
    walkers:
      - {start: [2.683, -0.298], goal: [6.643, -0.298], aggressive: false, speed: 0.412}
  - name: test_000447_circle_along
    group: circle
    path: {type: circle, diameter: 8.932, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000447]
    walkers:
      - {start: [3.751, -2.239], goal: [1.502, -0.07], via: [[4.151, -3.125], [4.345, -4.077], [4.323, -5.054], [4.085, -5.996], [3.645, -6.863], [3.023, -7.611], [2.251, -8.202], [1.368, -8.608], [0.417, -8.808], [-0.555, -8.792], [-1.499, -8.562], [-2.369, -8.128], [-3.121, -7.512], [-3.719, -6.745], [-4.131, -5.865], [-4.338, -4.915], [-4.33, -3.944], [-4.107, -2.998], [-3.679, -2.125], [-3.069, -1.368], [-2.307, -0.765], [-1.43, -0.346], [-0.482, -0.132]], aggressive: false, speed: 0.496}
      - {start: [4.548, -3.753], goal: [1.497, 0.172], via: [[4.595, -4.749], [4.427, -5.732], [4.051, -6.656], [3.488, -7.472], [2.758, -8.152], [1.9, -8.659], [0.952, -8.97], [-0.04, -9.07], [-1.031, -8.954], [-1.967, -8.629], [-2.817, -8.107], [-3.535, -7.415], [-4.087, -6.584], [-4.448, -5.655], [-4.6, -4.669], [-4.537, -3.68], [-4.26, -2.721], [-3.785, -1.845], [-3.131, -1.091], [-2.331, -0.496], [-1.428, -0.088], [-0.451, 0.116]], aggressive: false, speed: 0.445}
  - name: test_000448_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.848, 0.0], [4.902, 4.395]]}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [30000000448]
    static_positions: [[1.228, 1.454], [1.795, -1.539], [2.266, 1.533], [2.843, -1.603], [3.292, 1.506], [3.857, -1.526], [6.881, 2.468], [3.826, 2.372], [6.558, 3.475]]
    walkers:
      - {start: [5.022, 4.174], goal: [-1.5, -0.071], via: [[5.833, 0.41], [5.238, -0.071]], aggressive: false, speed: 0.958}
  - name: test_000449_straight_crossing
    group: straight
    path: {type: straight, length: 11.554}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000449]
    start_offset: [0.129, 0.408]
    walkers:
      - {start: [5.172, 4.069], goal: [4.44, -3.967], aggressive: false, speed: 0.817}
      - {start: [5.352, -4.962], goal: [6.167, 3.978], aggressive: false, speed: 0.794}
      - {start: [6.182, 5.8], goal: [5.285, -4.044], aggressive: false, speed: 0.826}
      - {start: [6.972, 4.121], goal: [7.138, -4.125], aggressive: true, speed: 0.763}
      - {start: [7.313, -5.162], goal: [7.126, 4.124], aggressive: false, speed: 0.868}
      - {start: [6.73, 6.697], goal: [6.949, -4.129], aggressive: false, speed: 0.789}
      - {start: [7.403, -7.242], goal: [7.173, 4.125], aggressive: false, speed: 0.966}
  - name: test_000450_straight_crowd
    group: straight
    path: {type: straight, length: 10.7}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [30000000450]
    crowd_center: [5.39, 0.257]
    crowd_radius: 4.098
    start_offset: [0.481, 0.414]
  - name: test_000451_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.176, 0.0], [1.548, -0.021], [1.915, -0.085], [2.272, -0.191], [2.615, -0.337], [2.939, -0.521], [3.239, -0.741], [3.512, -0.994], [3.755, -1.277], [3.963, -1.586], [5.108, -3.514], [5.307, -3.809], [5.539, -4.08], [5.8, -4.322], [6.087, -4.532], [6.396, -4.708], [6.724, -4.848], [7.065, -4.949], [7.416, -5.01], [7.772, -5.03], [9.875, -5.03]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000451]
    walkers:
      - {start: [12.525, -5.197], goal: [-2.0, -0.167], via: [[7.598, -5.187], [6.592, -4.971], [5.702, -4.452], [5.017, -3.678], [3.465, -1.195], [2.754, -0.608], [1.892, -0.256]], aggressive: false, speed: 0.887}
      - {start: [12.46, -6.128], goal: [-2.0, -1.098], via: [[7.486, -6.114], [6.178, -5.809], [5.104, -5.168], [4.226, -4.17], [2.743, -1.784], [1.675, -1.163]], aggressive: false, speed: 0.887}
  - name: test_000452_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.799, 0.0], [5.843, -1.64], [5.105, -7.435]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000452]
    static_positions: [[6.925, -3.422], [4.131, -3.736], [6.788, -4.72], [3.984, -4.99], [6.736, -5.919], [3.943, -6.069]]
    start_offset: [0.124, 0.11]
    walkers:
      - {start: [4.45, 2.999], goal: [1.835, -3.308], aggressive: false, speed: 0.876}
      - {start: [5.163, 3.879], goal: [2.132, -3.431], aggressive: false, speed: 0.704}
      - {start: [5.236, -3.821], goal: [-2.0, -0.326], via: [[5.477, -1.933], [2.758, -0.327]], aggressive: true, speed: 0.808}
  - name: test_000453_straight_crossing
    group: straight
    path: {type: straight, length: 5.843}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000453]
    start_offset: [0.207, 0.347]
    walkers:
      - {start: [5.022, 3.068], goal: [2.871, -2.987], aggressive: false, speed: 0.883}
      - {start: [2.818, -3.973], goal: [5.287, 2.974], aggressive: false, speed: 0.759}
      - {start: [5.321, 4.972], goal: [2.535, -2.868], aggressive: false, speed: 0.75}
      - {start: [6.032, 5.724], goal: [2.929, -3.008], aggressive: false, speed: 0.769}
  - name: test_000454_circle_crowd
    group: circle
    path: {type: circle, diameter: 9.172, clockwise: true}
    static: 0
    regular: 0
    aggressive: 2
    seeds: [30000000454]
    crowd_center: [-3.479, -6.865]
    crowd_radius: 4.615
    start_offset: [-0.488, 0.147]
  - name: test_000455_circle_along
    group: circle
    path: {type: circle, diameter: 7.052, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000455]
    walkers:
      - {start: [2.759, -1.522], goal: [1.503, -0.072], via: [[3.199, -2.344], [3.399, -3.255], [3.346, -4.186], [3.043, -5.068], [2.507, -5.839], [1.786, -6.431], [0.932, -6.806], [0.009, -6.936], [-0.915, -6.811], [-1.771, -6.441], [-2.495, -5.853], [-3.034, -5.084], [-3.342, -4.204], [-3.401, -3.273], [-3.205, -2.361], [-2.77, -1.536], [-2.128, -0.86], [-1.32, -0.381], [-0.419, -0.141]], aggressive: false, speed: 0.351}
      - {start: [3.497, -2.412], goal: [1.495, 0.188], via: [[3.668, -3.395], [3.57, -4.38], [3.207, -5.31], [2.608, -6.108], [1.816, -6.715], [0.89, -7.087], [-0.094, -7.196], [-1.079, -7.034], [-1.984, -6.613], [-2.742, -5.965], [-3.298, -5.136], [-3.611, -4.188], [-3.656, -3.199], [-3.432, -2.227], [-2.955, -1.35], [-2.26, -0.634], [-1.398, -0.132], [-0.44, 0.118]], aggressive: false, speed: 0.536}
  - name: test_000456_straight_head_on
    group: straight
    path: {type: straight, length: 8.96}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000456]
    start_offset: [0.422, -0.377]
    walkers:
      - {start: [9.047, 0.19], goal: [-2.0, 0.19], aggressive: true, speed: 0.774}
  - name: test_000457_straight_mixed
    group: straight
    path: {type: straight, length: 14.075}
    static: 3
    regular: 4
    aggressive: 2
    seeds: [30000000457]
    static_positions: [[5.229, -3.132], [5.438, -2.011], [4.353, -2.377]]
    crowd_center: [8.126, 0.012]
    crowd_radius: 4.849
    start_offset: [-0.105, 0.11]
  - name: test_000458_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 7.691, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000458]
    walkers:
      - {start: [-3.211, -5.711], goal: [-2.003, -0.079], via: [[-2.657, -6.44], [-1.936, -7.015], [-1.101, -7.392], [-0.199, -7.553], [0.714, -7.49], [1.585, -7.205], [2.364, -6.71], [2.993, -6.044], [3.44, -5.245], [3.678, -4.36], [3.691, -3.438], [3.479, -2.547], [3.055, -1.735], [2.446, -1.051], [1.682, -0.534], [0.82, -0.224]], aggressive: true, speed: 0.884}
      - {start: [-2.291, -5.318], goal: [-2.028, -1.069], via: [[-1.838, -5.854], [-1.264, -6.258], [-0.606, -6.501], [0.093, -6.567], [0.785, -6.453], [1.425, -6.166], [1.971, -5.725], [2.386, -5.159], [2.642, -4.506], [2.724, -3.809], [2.624, -3.114], [2.35, -2.468], [1.92, -1.913], [1.362, -1.486], [0.714, -1.217]], aggressive: true, speed: 0.884}
  - name: test_000459_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.672, 0.0], [7.318, -5.53], [3.387, -10.008], [0.252, -9.393]]}
    static: 11
    regular: 0
    aggressive: 0
    seeds: [30000000459]
    static_positions: [[3.813, -2.061], [2.535, 0.154], [8.825, -2.528], [5.463, 2.198], [6.388, -2.68], [5.951, -3.711], [5.157, -5.867], [6.783, -8.214], [4.364, -6.764], [6.124, -9.035], [3.472, -7.69]]
    start_offset: [-0.02, 0.128]
  - name: test_000460_straight_head_on_group
    group: straight
    path: {type: straight, length: 9.262}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000460]
    walkers:
      - {start: [10.113, 0.145], goal: [-2.0, 0.145], aggressive: false, speed: 0.902}
      - {start: [10.032, 1.028], goal: [-2.0, 1.028], aggressive: true, speed: 0.902}
      - {start: [10.224, 1.912], goal: [-2.0, 1.912], aggressive: false, speed: 0.902}
  - name: test_000461_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.9, 0.0], [6.63, -3.505], [8.709, -2.053]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000461]
    start_offset: [-0.279, -0.223]
    walkers:
      - {start: [9.244, -1.279], goal: [-2.0, 0.328], via: [[6.888, -2.924], [3.752, -0.35], [2.789, 0.328]], aggressive: false, speed: 0.924}
      - {start: [8.681, -0.46], goal: [-2.0, 1.322], via: [[6.324, -2.106], [7.228, -2.253], [4.435, 0.372], [2.791, 1.322]], aggressive: false, speed: 0.924}
      - {start: [8.189, 0.41], goal: [-2.0, 2.317], via: [[5.816, -1.248], [7.958, -1.574], [5.145, 1.069], [3.677, 2.145], [1.86, 2.317]], aggressive: false, speed: 0.924}
  - name: test_000462_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.598, 0.0], [1.991, -0.018], [2.38, -0.07], [2.763, -0.157], [3.137, -0.278], [3.498, -0.432], [3.845, -0.618], [4.173, -0.834], [4.481, -1.078], [4.765, -1.349], [6.397, -3.048], [6.688, -3.318], [7.008, -3.553], [7.353, -3.749], [7.719, -3.905], [8.099, -4.017], [8.491, -4.086], [8.887, -4.108], [10.307, -4.108]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000462]
    walkers:
      - {start: [5.699, -2.263], goal: [11.807, -4.068], via: [[6.366, -2.957], [7.104, -3.56], [7.974, -3.939], [8.916, -4.066]], aggressive: false, speed: 0.367}
      - {start: [4.607, -1.033], goal: [11.807, -3.989], via: [[6.559, -3.035], [7.28, -3.57], [8.113, -3.892]], aggressive: false, speed: 0.556}
      - {start: [3.008, -0.37], goal: [11.807, -4.234], via: [[3.817, -0.75], [4.52, -1.29], [6.445, -3.265], [7.214, -3.815], [8.11, -4.143]], aggressive: true, speed: 0.546}
  - name: test_000463_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.926, 0.0], [8.827, 3.371], [5.519, 7.086]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000463]
    static_positions: [[9.318, 0.953], [10.343, 0.843], [9.414, 5.928], [9.649, 6.894], [8.573, 6.629]]
    start_offset: [-0.428, -0.466]
  - name: test_000464_straight_head_on
    group: straight
    path: {type: straight, length: 13.097}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000464]
    walkers:
      - {start: [12.376, 0.344], goal: [-2.0, 0.344], aggressive: false, speed: 0.858}
      - {start: [14.791, 0.19], goal: [-2.0, 0.19], aggressive: false, speed: 0.947}
      - {start: [13.63, 0.144], goal: [-2.0, 0.144], aggressive: false, speed: 0.705}
  - name: test_000465_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.729, 0.0], [6.449, 4.228], [6.466, 9.755]]}
    static: 4
    regular: 5
    aggressive: 1
    seeds: [30000000465]
    static_positions: [[3.648, -1.915], [3.068, -1.172], [2.079, -1.683], [2.853, -2.563]]
    crowd_center: [7.19, 4.941]
    crowd_radius: 3.57
    walkers:
      - {start: [6.365, 10.331], goal: [-2.0, 0.103], via: [[6.347, 4.544], [6.108, 3.662], [4.7, 0.154]], aggressive: false, speed: 0.714}
      - {start: [5.489, 10.538], goal: [-2.0, 0.98], via: [[5.471, 4.683], [3.872, 0.492]], aggressive: true, speed: 0.714}
      - {start: [4.612, 10.531], goal: [-2.0, 1.856], via: [[4.594, 4.679], [3.058, 0.819], [3.852, 1.856]], aggressive: false, speed: 0.714}
  - name: test_000466_straight_mixed
    group: straight
    path: {type: straight, length: 7.684}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000466]
    static_positions: [[3.741, -0.442], [2.851, -0.831], [3.057, -1.823], [3.985, -1.471]]
    walkers:
      - {start: [12.31, 0.394], goal: [-2.0, 0.394], aggressive: false, speed: 0.746}
      - {start: [4.636, 0.362], goal: [-2.0, 0.362], aggressive: false, speed: 0.867}
  - name: test_000467_straight_groups
    group: straight
    path: {type: straight, length: 7.22}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000467]
    static_positions: [[4.622, -0.315], [3.7, -0.916], [4.139, -1.925], [5.037, -1.247]]
    start_offset: [-0.464, 0.392]
  - name: test_000468_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.089, 0.0], [5.507, -5.554], [1.513, -5.774]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [30000000468]
    static_positions: [[3.245, 1.625], [6.871, -1.76], [3.619, -2.673], [6.901, -3.021], [3.877, -3.833]]
    start_offset: [-0.491, -0.159]
  - name: test_000469_straight_empty
    group: straight
    path: {type: straight, length: 6.177}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000469]
    start_offset: [-0.39, 0.179]
  - name: test_000470_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.575, 0.0], [6.766, -2.322], [10.701, -0.541], [11.324, 2.954]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000470]
    static_positions: [[9.899, 1.877], [2.663, 1.105], [10.115, -2.952], [6.368, 0.783]]
    start_offset: [-0.3, 0.442]
  - name: test_000471_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.873, 0.0], [9.102, 2.803], [12.827, 4.14]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000471]
    start_offset: [-0.018, -0.052]
    walkers:
      - {start: [16.744, 5.827], goal: [-2.0, 0.264], via: [[9.448, 3.208], [8.544, 2.669], [5.752, 0.264]], aggressive: false, speed: 0.814}
      - {start: [16.462, 6.649], goal: [-2.0, 1.133], via: [[9.161, 4.028], [7.98, 3.33], [5.783, 1.423]], aggressive: false, speed: 0.814}
      - {start: [16.188, 7.474], goal: [-2.0, 2.003], via: [[8.88, 4.851], [7.419, 3.994], [5.22, 2.085]], aggressive: true, speed: 0.814}
  - name: test_000472_circle_mixed
    group: circle
    path: {type: circle, diameter: 7.759, clockwise: true}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000472]
    static_positions: [[4.168, -7.075], [1.776, -5.746]]
    walkers:
      - {start: [-7.783, -0.264], goal: [0.099, -5.299], aggressive: false, speed: 0.782}
      - {start: [-8.091, 0.946], goal: [0.559, -4.579], aggressive: true, speed: 0.837}
      - {start: [-8.848, 1.455], goal: [0.57, -4.561], aggressive: false, speed: 0.801}
  - name: test_000473_circle_empty
    group: circle
    path: {type: circle, diameter: 7.07, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000473]
  - name: test_000474_circle_crowd
    group: circle
    path: {type: circle, diameter: 4.096, clockwise: true}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [30000000474]
    crowd_center: [-0.985, -3.435]
    crowd_radius: 4.642
    start_offset: [0.341, -0.051]
  - name: test_000475_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.422, 0.0], [6.768, 2.984], [5.591, 6.302]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000475]
    static_positions: [[6.142, 5.189], [8.173, 1.123], [5.679, 0.86], [5.574, -0.181], [3.815, 2.711], [8.312, 4.862]]
  - name: test_000476_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.255, 0.0], [2.651, 0.014], [3.046, 0.056], [3.437, 0.126], [3.822, 0.224], [4.199, 0.348], [4.566, 0.499], [4.922, 0.676], [5.264, 0.877], [5.591, 1.102], [5.901, 1.35], [7.66, 2.858], [7.949, 3.088], [8.256, 3.293], [8.578, 3.475], [8.913, 3.63], [9.26, 3.758], [9.615, 3.859], [9.978, 3.931], [10.344, 3.974], [10.714, 3.989], [13.495, 3.989]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000476]
    walkers:
      - {start: [16.31, 3.776], goal: [-2.0, -0.213], via: [[10.48, 3.767], [9.567, 3.623], [8.697, 3.293], [7.92, 2.793], [5.676, 0.903], [4.818, 0.387], [3.881, 0.022], [2.886, -0.175]], aggressive: true, speed: 0.669}
      - {start: [16.369, 2.882], goal: [-2.0, -1.107], via: [[10.558, 2.874], [9.834, 2.769], [9.121, 2.505], [8.502, 2.113], [6.258, 0.22], [5.234, -0.405], [4.165, -0.827], [2.996, -1.063]], aggressive: false, speed: 0.669}
  - name: test_000477_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.525, -4.189], [4.37, -9.572]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [30000000477]
    static_positions: [[5.897, -7.087], [2.681, -4.483]]
    walkers:
      - {start: [4.906, -7.981], goal: [-2.0, 1.023], via: [[3.627, -4.25], [4.665, -1.192], [3.917, 1.023]], aggressive: false, speed: 0.774}
  - name: test_000478_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.691, 0.0], [8.515, -1.814]]}
    static: 6
    regular: 3
    aggressive: 1
    seeds: [30000000478]
    static_positions: [[5.867, -1.957], [6.789, -1.379], [5.926, -0.865], [3.52, 2.741], [2.495, 2.235], [3.446, 1.683]]
    crowd_center: [5.491, -0.823]
    crowd_radius: 4.234
  - name: test_000479_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.808, 0.0], [3.184, 0.019], [3.556, 0.076], [3.921, 0.17], [4.274, 0.3], [4.613, 0.465], [4.933, 0.664], [5.231, 0.893], [5.505, 1.152], [5.752, 1.437], [5.968, 1.745], [6.153, 2.074], [6.303, 2.419], [6.418, 2.778], [6.496, 3.146], [6.536, 3.521], [6.69, 6.208], [6.726, 6.6], [6.789, 6.988], [6.878, 7.371], [6.994, 7.747], [7.135, 8.114], [7.301, 8.471], [7.491, 8.815], [7.704, 9.146], [7.94, 9.461], [8.196, 9.759], [8.473, 10.038], [8.768, 10.298], [9.08, 10.537], [9.408, 10.755], [9.75, 10.949], [10.105, 11.119], [10.47, 11.264], [10.845, 11.384], [11.227, 11.478], [11.614, 11.545], [12.006, 11.585], [12.399, 11.599], [13.773, 11.599]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000479]
    walkers:
      - {start: [4.713, 0.257], goal: [15.273, 11.364], via: [[5.562, 0.883], [6.224, 1.72], [6.633, 2.693], [6.98, 6.695], [7.205, 7.628], [7.588, 8.504], [8.118, 9.302], [8.78, 9.995], [9.548, 10.561], [10.41, 10.987], [11.323, 11.255], [12.282, 11.36]], aggressive: false, speed: 0.421}
      - {start: [6.702, 5.478], goal: [-2.0, -0.054], via: [[6.591, 3.57], [6.423, 2.619], [6.025, 1.737], [5.413, 0.991], [4.634, 0.421], [3.735, 0.067], [2.776, -0.054]], aggressive: false, speed: 0.89}
      - {start: [12.797, 11.804], goal: [-2.0, 0.205], via: [[11.812, 11.772], [10.834, 11.591], [9.892, 11.245], [9.028, 10.748], [8.256, 10.111], [7.607, 9.359], [7.091, 8.503], [6.726, 7.574], [6.521, 6.593], [6.34, 3.693], [6.201, 2.782], [5.844, 1.944], [5.292, 1.233], [4.567, 0.681], [3.727, 0.332], [2.815, 0.206]], aggressive: true, speed: 0.651}
  - name: test_000480_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.123, 0.0], [3.755, 5.762], [7.971, 3.037], [8.117, -0.751]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000480]
  - name: test_000481_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.551, 0.0], [1.944, 0.027], [2.33, 0.106], [2.702, 0.237], [3.052, 0.417], [3.375, 0.643], [3.665, 0.911], [4.703, 2.01], [4.956, 2.248], [5.235, 2.455], [5.536, 2.629], [5.855, 2.766], [6.188, 2.866], [6.53, 2.926], [6.877, 2.946], [8.818, 2.946]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000481]
    walkers:
      - {start: [4.724, 1.959], goal: [10.318, 2.896], via: [[5.491, 2.545], [6.401, 2.853]], aggressive: false, speed: 0.61}
  - name: test_000482_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.958, 0.0], [2.342, -0.014], [2.725, -0.054], [3.104, -0.122], [3.477, -0.216], [3.843, -0.337], [4.199, -0.483], [4.544, -0.654], [4.876, -0.848], [5.194, -1.066], [5.495, -1.306], [5.779, -1.566], [6.043, -1.846], [6.287, -2.144], [6.51, -2.458], [6.709, -2.787], [6.885, -3.129], [7.036, -3.483], [7.162, -3.847], [7.262, -4.219], [7.372, -4.59], [7.527, -4.945], [7.723, -5.278], [7.959, -5.585], [8.23, -5.861], [8.533, -6.102], [8.863, -6.305], [9.215, -6.465], [9.584, -6.582], [9.965, -6.652], [10.351, -6.676], [12.57, -6.676]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000482]
    start_offset: [-0.467, 0.234]
    walkers:
      - {start: [5.788, -1.454], goal: [14.07, -6.587], via: [[6.41, -2.164], [6.9, -2.964], [7.523, -4.713], [7.992, -5.482], [8.658, -6.075], [9.473, -6.453], [10.366, -6.585]], aggressive: true, speed: 0.624}
      - {start: [2.712, -0.276], goal: [14.07, -6.894], via: [[3.612, -0.49], [4.458, -0.859], [5.232, -1.375], [5.896, -2.011], [6.443, -2.768], [6.845, -3.604], [7.121, -4.511], [7.578, -5.443], [8.283, -6.181], [9.193, -6.687], [10.19, -6.884]], aggressive: true, speed: 0.324}
      - {start: [5.187, -0.891], goal: [14.07, -6.535], via: [[5.963, -1.556], [6.6, -2.346], [7.086, -3.243], [7.771, -5.083], [8.378, -5.799], [9.189, -6.297], [10.103, -6.52]], aggressive: false, speed: 0.643}
  - name: test_000483_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.824, 0.0], [6.734, 3.925]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [30000000483]
    static_positions: [[4.226, 2.122], [4.252, 3.292], [3.055, 3.214], [3.2, 2.136], [6.856, 0.328], [6.594, 1.359]]
    start_offset: [0.373, 0.007]
    walkers:
      - {start: [4.261, -0.081], goal: [7.463, 5.238], via: [[5.057, 0.293]], aggressive: false, speed: 0.435}
  - name: test_000484_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.915, 0.0], [2.297, -0.013], [2.678, -0.053], [3.055, -0.118], [3.427, -0.209], [3.792, -0.326], [4.147, -0.467], [4.493, -0.632], [4.826, -0.821], [5.145, -1.032], [5.449, -1.265], [5.737, -1.517], [6.006, -1.789], [6.256, -2.079], [6.486, -2.386], [6.694, -2.707], [6.879, -3.042], [7.041, -3.389], [7.722, -4.988], [7.883, -5.312], [8.08, -5.614], [8.312, -5.892], [8.574, -6.14], [8.863, -6.357], [9.175, -6.538], [9.507, -6.682], [9.853, -6.786], [10.209, -6.849], [10.569, -6.87], [11.923, -6.87]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000484]
    start_offset: [-0.16, 0.063]
    walkers:
      - {start: [8.367, -5.841], goal: [-2.0, 0.071], via: [[7.848, -5.083], [7.1, -3.349], [6.648, -2.506], [6.061, -1.749], [5.355, -1.104], [4.553, -0.585], [3.669, -0.212], [2.738, 0.006]], aggressive: false, speed: 0.986}
      - {start: [6.509, -2.233], goal: [-2.0, 0.111], via: [[5.903, -1.527], [5.183, -0.927], [4.38, -0.456], [3.51, -0.121], [2.592, 0.067]], aggressive: false, speed: 0.936}
      - {start: [11.105, -4.038], goal: [3.557, -4.324], aggressive: false, speed: 0.839}
      - {start: [2.779, -3.673], goal: [11.079, -3.359], aggressive: false, speed: 0.905}
      - {start: [12.603, -3.824], goal: [3.551, -4.167], aggressive: true, speed: 0.821}
      - {start: [10.891, -6.998], goal: [-2.0, -0.128], via: [[9.923, -6.927], [9.005, -6.587], [8.231, -5.986], [7.672, -5.176], [6.919, -3.431], [6.483, -2.617], [5.918, -1.887], [5.236, -1.263], [4.458, -0.759], [3.611, -0.402], [2.711, -0.19]], aggressive: false, speed: 0.94}
      - {start: [10.672, -7.961], goal: [-2.0, -1.091], via: [[9.379, -7.782], [8.165, -7.194], [7.224, -6.28], [6.619, -5.181], [5.867, -3.466], [5.425, -2.792], [4.877, -2.214], [4.252, -1.75], [3.514, -1.39], [2.769, -1.175]], aggressive: false, speed: 0.94}
  - name: test_000485_scurve_empty
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.659, 0.0], [2.054, 0.016], [2.447, 0.063], [2.834, 0.14], [3.215, 0.249], [3.585, 0.387], [3.943, 0.553], [4.287, 0.748], [4.615, 0.969], [4.924, 1.216], [5.213, 1.486], [5.479, 1.779], [5.721, 2.091], [5.938, 2.422], [6.128, 2.768], [6.29, 3.129], [6.423, 3.501], [6.526, 3.883], [7.011, 6.015], [7.117, 6.389], [7.261, 6.75], [7.441, 7.095], [7.657, 7.419], [7.904, 7.719], [8.181, 7.991], [8.485, 8.234], [8.813, 8.444], [9.16, 8.619], [9.524, 8.757], [9.9, 8.856], [10.284, 8.916], [10.672, 8.937], [13.558, 8.937]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000485]
  - name: test_000486_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.055, 0.0], [2.452, 0.014], [2.847, 0.057], [3.238, 0.127], [3.623, 0.225], [4.0, 0.35], [4.368, 0.502], [4.723, 0.68], [5.065, 0.882], [5.391, 1.108], [5.701, 1.357], [5.992, 1.628], [6.263, 1.918], [6.513, 2.227], [6.74, 2.553], [6.943, 2.894], [7.122, 3.249], [7.302, 3.585], [7.524, 3.895], [7.783, 4.175], [8.076, 4.42], [8.397, 4.626], [8.741, 4.789], [9.103, 4.908], [9.478, 4.98], [9.858, 5.004], [11.613, 5.004]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000486]
    start_offset: [-0.33, 0.092]
    walkers:
      - {start: [6.414, 1.657], goal: [13.113, 4.715], via: [[7.01, 2.444], [7.462, 3.273], [7.969, 3.946], [8.641, 4.422], [9.453, 4.681]], aggressive: false, speed: 0.561}
      - {start: [4.282, 0.589], goal: [13.113, 5.117], via: [[5.111, 1.052], [5.852, 1.652], [6.473, 2.369], [7.498, 4.034], [8.269, 4.676], [9.205, 5.043]], aggressive: false, speed: 0.335}
      - {start: [3.187, 0.384], goal: [13.113, 5.264], via: [[4.087, 0.667], [4.915, 1.097], [5.662, 1.676], [6.29, 2.364], [7.319, 4.05], [8.126, 4.761], [9.111, 5.171]], aggressive: false, speed: 0.698}
  - name: test_000487_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.645, 0.0], [6.222, -3.579], [10.282, -2.979]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000487]
    walkers:
      - {start: [5.333, -0.516], goal: [-2.0, -0.39], aggressive: true, speed: 0.7}
      - {start: [4.382, -0.74], goal: [-2.0, -1.364], via: [[5.238, -1.364]], aggressive: true, speed: 0.7}
      - {start: [3.415, -0.865], goal: [-2.0, -2.339], via: [[5.211, -2.339]], aggressive: false, speed: 0.7}
  - name: test_000488_straight_crossing
    group: straight
    path: {type: straight, length: 10.174}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000488]
    start_offset: [-0.292, -0.042]
    walkers:
      - {start: [7.646, 4.374], goal: [5.204, -4.572], aggressive: false, speed: 0.787}
      - {start: [4.803, -5.419], goal: [7.487, 4.417], aggressive: true, speed: 0.922}
      - {start: [8.136, 6.154], goal: [5.208, -4.573], aggressive: false, speed: 0.758}
      - {start: [3.796, -7.058], goal: [6.967, 4.559], aggressive: false, speed: 0.913}
  - name: test_000489_circle_along
    group: circle
    path: {type: circle, diameter: 4.746, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000489]
    start_offset: [0.145, -0.279]
    walkers:
      - {start: [2.639, -2.359], goal: [1.487, 0.331], via: [[2.424, -3.418], [1.802, -4.301], [0.879, -4.861], [-0.191, -5.005], [-1.23, -4.708], [-2.063, -4.02], [-2.55, -3.056], [-2.614, -1.999], [-2.245, -0.984], [-1.5, -0.201], [-0.505, 0.218]], aggressive: false, speed: 0.631}
      - {start: [2.238, -3.607], goal: [1.491, 0.247], via: [[1.572, -4.388], [0.652, -4.844], [-0.373, -4.901], [-1.338, -4.552], [-2.078, -3.862], [-2.495, -2.924], [-2.511, -1.898], [-2.122, -0.948], [-1.39, -0.228], [-0.449, 0.144]], aggressive: false, speed: 0.495}
  - name: test_000490_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.806, 0.0], [9.4, 4.422], [7.118, 7.847], [3.068, 5.291]]}
    static: 9
    regular: 4
    aggressive: 1
    seeds: [30000000490]
    static_positions: [[1.041, 1.458], [1.714, -1.502], [2.378, 1.482], [2.977, -1.413], [3.589, 1.543], [4.274, -1.423], [5.699, 2.139], [8.376, 0.738], [6.553, 3.124]]
    crowd_center: [7.997, 6.425]
    crowd_radius: 4.674
    start_offset: [0.256, -0.026]
  - name: test_000491_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.91, 0.0], [6.036, -4.569]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000491]
    walkers:
      - {start: [7.58, -7.164], goal: [-2.0, -0.191], via: [[2.799, -0.191]], aggressive: false, speed: 0.685}
      - {start: [6.766, -7.519], goal: [-2.0, -1.063], via: [[2.484, -1.261]], aggressive: false, speed: 0.685}
      - {start: [5.961, -7.886], goal: [-2.0, -1.935], via: [[1.728, -1.7], [2.685, -1.935]], aggressive: false, speed: 0.685}
  - name: test_000492_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.523, 0.0], [2.921, -0.014], [3.318, -0.054], [3.712, -0.122], [4.099, -0.217], [4.48, -0.338], [4.851, -0.484], [5.211, -0.656], [5.559, -0.851], [5.892, -1.07], [6.21, -1.312], [6.511, -1.574], [6.793, -1.856], [7.055, -2.157], [7.296, -2.475], [7.515, -2.809], [7.71, -3.157], [7.881, -3.518], [8.027, -3.889], [8.148, -4.269], [8.242, -4.657], [8.309, -5.05], [8.35, -5.447], [8.363, -5.846], [8.349, -6.245], [8.308, -6.642], [8.029, -8.652], [7.994, -9.039], [7.996, -9.427], [8.035, -9.814], [8.11, -10.195], [8.221, -10.567], [8.366, -10.927], [8.545, -11.272], [8.756, -11.598], [8.997, -11.903], [9.266, -12.183], [9.56, -12.437], [9.877, -12.662], [10.214, -12.856], [10.567, -13.017], [10.935, -13.143], [11.312, -13.235], [11.697, -13.29], [12.085, -13.308], [13.301, -13.308]]}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [30000000492]
    static_positions: [[1.409, 1.398], [1.793, -1.374], [2.288, 1.38], [2.601, -1.353], [3.173, 1.327], [4.208, 1.253], [3.951, -1.648], [5.322, 0.879], [6.204, 0.403], [5.012, -2.234]]
    start_offset: [0.108, -0.039]
  - name: test_000493_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.368, clockwise: true}
    static: 3
    regular: 3
    aggressive: 3
    seeds: [30000000493]
    static_positions: [[-0.619, -1.978], [-0.174, -2.915], [0.596, -2.0]]
    crowd_center: [-2.278, -4.275]
    crowd_radius: 4.122
    start_offset: [0.292, -0.025]
  - name: test_000494_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.766, 3.805]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [30000000494]
    static_positions: [[6.392, 2.878], [5.294, 3.258], [5.033, 2.167], [6.062, 1.925]]
    walkers:
      - {start: [1.076, 7.891], goal: [-2.0, 0.347], via: [[3.447, 0.581]], aggressive: false, speed: 0.641}
      - {start: [0.145, 7.682], goal: [-2.0, 1.297], via: [[2.53, 0.328], [3.799, 1.297]], aggressive: false, speed: 0.641}
      - {start: [2.973, -0.061], goal: [2.361, 5.251], via: [[3.905, -0.061], [3.799, 0.815]], aggressive: false, speed: 0.547}
      - {start: [3.863, 0.463], goal: [2.315, 5.236], aggressive: true, speed: 0.62}
  - name: test_000495_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.673, 0.0], [5.813, -3.998], [1.828, -3.648]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000495]
    start_offset: [0.248, -0.186]
    walkers:
      - {start: [5.358, -0.249], goal: [0.356, -3.268], via: [[5.55, -3.624]], aggressive: false, speed: 0.476}
      - {start: [4.43, -0.276], goal: [0.358, -3.242], via: [[5.396, -0.276], [5.525, -3.648]], aggressive: true, speed: 0.531}
      - {start: [3.436, -0.044], goal: [0.338, -3.472], via: [[5.374, -0.044], [5.654, -0.722], [5.755, -3.626], [5.163, -3.896]], aggressive: false, speed: 0.618}
  - name: test_000496_straight_crowd
    group: straight
    path: {type: straight, length: 11.785}
    static: 0
    regular: 3
    aggressive: 0
    seeds: [30000000496]
    crowd_center: [4.094, -0.827]
    crowd_radius: 4.378
  - name: test_000497_circle_crossing
    group: circle
    path: {type: circle, diameter: 4.874, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000497]
    walkers:
      - {start: [0.685, 5.005], goal: [-5.033, -2.431], aggressive: false, speed: 0.756}
      - {start: [-5.327, -3.278], goal: [0.91, 4.832], aggressive: false, speed: 0.767}
      - {start: [1.942, 6.185], goal: [-4.814, -2.6], aggressive: false, speed: 0.995}
  - name: test_000498_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.656, 0.0], [3.039, 0.015], [3.42, 0.059], [3.797, 0.133], [4.166, 0.235], [4.527, 0.365], [4.876, 0.523], [5.213, 0.707], [5.534, 0.917], [5.838, 1.151], [6.123, 1.407], [6.387, 1.685], [6.629, 1.982], [6.848, 2.297], [7.041, 2.628], [7.209, 2.973], [7.35, 3.33], [7.462, 3.697], [8.004, 5.738], [8.118, 6.112], [8.259, 6.477], [8.426, 6.83], [8.618, 7.171], [8.835, 7.496], [9.075, 7.805], [9.337, 8.096], [9.619, 8.367], [9.92, 8.616], [10.238, 8.843], [10.573, 9.047], [10.921, 9.225], [11.281, 9.378], [11.651, 9.503], [12.029, 9.602], [12.414, 9.673], [12.803, 9.716], [13.194, 9.73], [15.585, 9.73]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [30000000498]
    walkers:
      - {start: [2.895, 3.843], goal: [6.972, -2.636], aggressive: false, speed: 0.845}
      - {start: [6.915, -3.671], goal: [2.388, 3.523], aggressive: false, speed: 0.71}
      - {start: [7.865, 11.977], goal: [13.925, 6.556], aggressive: false, speed: 0.891}
      - {start: [15.028, 6.145], goal: [8.15, 12.297], aggressive: false, speed: 0.93}
  - name: test_000499_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.867, 0.0], [2.252, 0.02], [2.633, 0.081], [3.005, 0.181], [3.364, 0.32], [3.707, 0.496], [4.03, 0.706], [4.328, 0.95], [4.6, 1.223], [4.841, 1.524], [5.049, 1.848], [5.222, 2.193], [6.22, 4.47], [6.392, 4.822], [6.593, 5.16], [6.821, 5.479], [7.075, 5.779], [7.353, 6.057], [7.652, 6.311], [7.972, 6.539], [8.309, 6.74], [8.662, 6.912], [9.027, 7.055], [9.404, 7.167], [9.788, 7.248], [10.177, 7.296], [10.57, 7.313], [12.298, 7.313]]}
    static: 3
    regular: 3
    aggressive: 0
    seeds: [30000000499]
    static_positions: [[8.868, 6.202], [7.087, 5.518], [3.094, 3.07]]
    crowd_center: [4.566, 1.914]
    crowd_radius: 3.583
