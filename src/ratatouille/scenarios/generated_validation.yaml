# Generated scenes (src/ratatouille/sim/generator.py); do not edit by hand. Made with:
#   ratatouille scenes --split validation --count 150 --out src/ratatouille/scenarios/generated_validation.yaml
# Split validation: seeds 20000000000..20000000149, one episode per scene; group = path family, name = SPLIT_INDEX_FAMILY_LAYOUT.
# Generator config: the defaults (GeneratorConfig())
# 150 scenes, people per scene: min 0, mean 4.6, max 17
# family: straight 45, polyline 48, scurve 29, circle 28
# layout: empty 6, standing 19, corridor 12, groups 20, crossing 17, along 6, head_on 13, head_on_group 16, crowd 13, mixed 28
# people: 387 standing, 209 walkers, 100 crossing-circle; 97 aggressive; 78 scenes start off the path
# Schema: docs/simulator.md.
name: generated_validation
scenarios:
  - name: validation_000000_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.533, 0.0], [2.918, 0.019], [3.3, 0.075], [3.675, 0.169], [4.038, 0.299], [4.388, 0.463], [4.719, 0.661], [5.029, 0.891], [5.316, 1.149], [5.576, 1.435], [5.807, 1.744], [6.006, 2.075], [6.172, 2.423], [6.303, 2.786], [7.022, 5.126], [7.146, 5.485], [7.295, 5.835], [7.469, 6.172], [7.666, 6.497], [7.886, 6.807], [8.126, 7.101], [8.387, 7.377], [8.667, 7.633], [8.965, 7.87], [9.278, 8.085], [9.605, 8.277], [9.946, 8.445], [10.297, 8.589], [10.658, 8.708], [11.026, 8.801], [11.4, 8.868], [11.778, 8.908], [12.157, 8.922], [13.209, 8.922]]}
    static: 0
    regular: 4
    aggressive: 0
    seeds: [20000000000]
    crowd_center: [8.22, 6.477]
    crowd_radius: 3.77
    start_offset: [-0.245, -0.16]
    walkers:
      - {start: [2.539, 4.85], goal: [7.626, -2.957], aggressive: true, speed: 0.704}
      - {start: [8.203, -3.479], goal: [2.705, 4.958], aggressive: true, speed: 0.968}
      - {start: [1.974, 6.278], goal: [7.883, -2.79], aggressive: false, speed: 0.947}
      - {start: [9.099, -4.69], goal: [2.78, 5.008], aggressive: true, speed: 0.815}
  - name: validation_000001_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.525, 0.0], [5.773, 5.859], [4.044, 8.464], [1.396, 9.589]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000001]
    walkers:
      - {start: [1.501, 9.451], goal: [-2.0, 0.086], via: [[3.266, 8.701], [4.06, 8.284], [5.651, 5.887], [5.447, 0.202], [4.713, 0.086]], aggressive: true, speed: 0.656}
      - {start: [5.219, 1.461], goal: [-2.0, 0.367], via: [[5.177, 0.471]], aggressive: true, speed: 0.999}
  - name: validation_000002_circle_corridor
    group: circle
    path: {type: circle, diameter: 9.621, clockwise: true}
    static: 15
    regular: 0
    aggressive: 0
    seeds: [20000000002]
    static_positions: [[0.512, -10.962], [0.004, -8.278], [-0.688, -10.88], [-1.799, -10.791], [-1.323, -7.934], [-2.855, -10.216], [-3.81, -9.725], [-2.346, -7.316], [-4.664, -8.837], [-5.244, -7.95], [-3.197, -6.234], [-5.802, -6.695], [-6.082, -5.757], [-3.435, -4.985], [-6.207, -4.469]]
    start_offset: [0.105, 0.124]
  - name: validation_000003_straight_mixed
    group: straight
    path: {type: straight, length: 9.615}
    static: 11
    regular: 0
    aggressive: 0
    seeds: [20000000003]
    static_positions: [[3.271, 0.035], [7.875, 0.051], [5.738, 1.31], [6.346, 0.057], [1.309, 1.516], [1.833, -1.535], [2.492, 1.518], [3.633, 1.444], [4.913, 1.534], [7.153, 1.49], [8.304, 1.549]]
    start_offset: [0.248, 0.38]
  - name: validation_000004_straight_crossing
    group: straight
    path: {type: straight, length: 12.214}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000004]
    walkers:
      - {start: [3.689, 3.617], goal: [4.264, -3.667], aggressive: true, speed: 0.995}
      - {start: [4.349, 4.757], goal: [5.009, -3.608], aggressive: false, speed: 0.888}
      - {start: [4.229, 5.835], goal: [4.975, -3.611], aggressive: false, speed: 0.81}
      - {start: [3.288, 4.559], goal: [5.416, -4.014], aggressive: true, speed: 0.973}
      - {start: [5.568, -4.814], goal: [3.365, 4.063], aggressive: true, speed: 0.913}
      - {start: [2.787, 5.594], goal: [5.186, -4.071], aggressive: false, speed: 0.855}
  - name: validation_000005_straight_head_on_group
    group: straight
    path: {type: straight, length: 8.876}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000005]
    start_offset: [0.3, 0.481]
    walkers:
      - {start: [10.801, -0.198], goal: [-2.0, -0.198], aggressive: true, speed: 0.8}
      - {start: [11.041, -1.189], goal: [-2.0, -1.189], aggressive: false, speed: 0.8}
  - name: validation_000006_straight_corridor
    group: straight
    path: {type: straight, length: 11.193}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [20000000006]
    static_positions: [[2.313, 1.401], [2.742, -1.435], [3.117, 1.463], [3.499, -1.475], [3.981, 1.52], [4.36, -1.357], [4.823, 1.512], [5.235, -1.507], [6.421, 1.444]]
    start_offset: [-0.145, -0.484]
  - name: validation_000007_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.611, 0.0], [5.239, 5.065]]}
    static: 4
    regular: 2
    aggressive: 0
    seeds: [20000000007]
    static_positions: [[4.483, 2.67], [4.862, 3.664], [2.421, 3.773], [2.347, -2.23]]
    crowd_center: [3.23, 1.007]
    crowd_radius: 4.228
  - name: validation_000008_circle_mixed
    group: circle
    path: {type: circle, diameter: 8.831, clockwise: false}
    static: 6
    regular: 3
    aggressive: 3
    seeds: [20000000008]
    static_positions: [[0.905, 7.36], [1.013, 10.138], [-0.052, 10.165], [-0.295, 7.398], [-1.133, 10.1], [-2.083, 9.869]]
    crowd_center: [3.42, 7.182]
    crowd_radius: 4.378
  - name: validation_000009_circle_standing
    group: circle
    path: {type: circle, diameter: 4.509, clockwise: false}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000009]
    static_positions: [[-2.073, 3.063], [-0.416, 4.509], [1.847, 4.987], [3.076, 1.055], [-0.133, 2.251]]
  - name: validation_000010_straight_corridor
    group: straight
    path: {type: straight, length: 6.059}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000010]
    static_positions: [[1.315, 1.29], [1.971, -1.302], [2.604, 1.333], [3.184, -1.437], [3.787, 1.302], [4.429, -1.407]]
    walkers:
      - {start: [5.941, 0.083], goal: [-1.5, 0.083], aggressive: false, speed: 0.743}
  - name: validation_000011_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.248, 0.0], [7.741, -2.689]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000011]
    static_positions: [[2.941, -0.359], [2.779, -1.407], [7.242, 0.041], [8.154, 0.626], [7.2, 1.014]]
  - name: validation_000012_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.045, 0.0], [2.409, -0.024], [2.765, -0.097], [3.109, -0.217], [3.434, -0.382], [3.733, -0.589], [4.003, -0.834], [4.237, -1.113], [4.431, -1.421], [4.583, -1.752], [5.221, -3.439], [5.371, -3.792], [5.549, -4.131], [5.754, -4.455], [5.984, -4.761], [6.238, -5.048], [6.514, -5.313], [6.81, -5.556], [7.125, -5.773], [7.457, -5.965], [7.803, -6.129], [8.161, -6.265], [8.529, -6.372], [8.904, -6.448], [9.285, -6.494], [9.667, -6.51], [12.012, -6.51]]}
    static: 9
    regular: 2
    aggressive: 1
    seeds: [20000000012]
    static_positions: [[6.618, -2.973], [4.165, -4.753], [6.92, -3.75], [5.365, -6.086], [7.567, -4.446], [6.45, -7.177], [8.211, -4.868], [10.13, -6.429], [9.599, -5.529]]
    crowd_center: [5.085, -1.974]
    crowd_radius: 4.828
  - name: validation_000013_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.708, 3.786], [4.252, 7.988]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000013]
    walkers:
      - {start: [-0.904, 8.054], goal: [8.124, 4.398], aggressive: false, speed: 0.994}
      - {start: [8.841, 3.519], goal: [-1.109, 7.548], aggressive: false, speed: 0.868}
      - {start: [-2.835, 8.586], goal: [8.037, 4.183], aggressive: false, speed: 0.8}
      - {start: [10.616, 2.6], goal: [-1.178, 7.376], aggressive: false, speed: 0.907}
      - {start: [-4.546, 9.662], goal: [8.17, 4.512], aggressive: true, speed: 0.917}
      - {start: [-5.556, 9.817], goal: [8.082, 4.294], aggressive: false, speed: 0.702}
      - {start: [-6.661, 9.739], goal: [7.899, 3.843], aggressive: true, speed: 0.9}
  - name: validation_000014_scurve_along
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.241, 0.0], [2.639, 0.015], [3.034, 0.06], [3.424, 0.135], [3.808, 0.238], [4.183, 0.371], [4.547, 0.531], [4.897, 0.719], [5.233, 0.932], [5.551, 1.17], [5.851, 1.431], [6.13, 1.714], [6.387, 2.018], [6.62, 2.34], [6.828, 2.678], [7.01, 3.032], [7.165, 3.398], [7.292, 3.775], [7.39, 4.16], [7.459, 4.552], [7.498, 4.947], [7.541, 5.332], [7.623, 5.711], [7.742, 6.08], [7.897, 6.435], [8.088, 6.773], [8.311, 7.09], [8.566, 7.383], [8.848, 7.648], [9.155, 7.884], [9.485, 8.088], [9.834, 8.258], [10.198, 8.392], [10.573, 8.488], [10.956, 8.547], [11.344, 8.566], [12.867, 8.566]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000014]
    walkers:
      - {start: [3.195, 0.041], goal: [14.367, 8.517], via: [[4.155, 0.309], [5.048, 0.757], [5.842, 1.358], [6.508, 2.102], [7.025, 2.953], [7.372, 3.89], [7.714, 5.832], [8.118, 6.72], [8.734, 7.474], [9.522, 8.047], [10.43, 8.401], [11.398, 8.516]], aggressive: false, speed: 0.436}
      - {start: [5.863, 1.369], goal: [14.367, 8.511], via: [[6.526, 2.116], [7.039, 2.968], [7.382, 3.906], [7.724, 5.844], [8.13, 6.728], [8.746, 7.477], [9.532, 8.046], [10.439, 8.397], [11.403, 8.511]], aggressive: false, speed: 0.472}
  - name: validation_000015_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.622, 0.0], [1.998, 0.014], [2.371, 0.055], [2.741, 0.123], [3.105, 0.217], [3.461, 0.338], [3.808, 0.484], [4.143, 0.655], [4.464, 0.85], [4.771, 1.068], [5.061, 1.308], [5.332, 1.568], [6.987, 3.269], [7.274, 3.536], [7.586, 3.774], [7.921, 3.979], [8.274, 4.149], [8.642, 4.284], [9.022, 4.381], [9.41, 4.439], [9.802, 4.459], [11.774, 4.459]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [20000000015]
    static_positions: [[1.602, 1.444], [2.338, -1.484], [2.354, 1.526], [10.357, 4.517], [4.527, 1.077], [3.362, 1.254], [3.175, -0.96]]
    start_offset: [-0.147, -0.317]
  - name: validation_000016_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.554, 0.0], [1.931, -0.021], [2.305, -0.082], [2.669, -0.184], [3.02, -0.325], [3.354, -0.504], [3.666, -0.717], [3.953, -0.964], [4.212, -1.24], [4.439, -1.543], [4.632, -1.869], [4.788, -2.213], [5.71, -4.588], [5.86, -4.936], [6.033, -5.272], [6.23, -5.596], [6.45, -5.905], [6.69, -6.197], [6.951, -6.472], [7.23, -6.728], [7.527, -6.963], [7.839, -7.177], [8.166, -7.368], [8.506, -7.536], [8.856, -7.68], [9.216, -7.798], [9.583, -7.89], [9.956, -7.957], [10.333, -7.997], [10.711, -8.01], [12.517, -8.01]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000016]
    start_offset: [-0.113, -0.446]
    walkers:
      - {start: [10.913, -5.044], goal: [9.008, -10.817], aggressive: false, speed: 0.952}
      - {start: [8.39, -11.257], goal: [10.487, -4.903], aggressive: false, speed: 0.867}
      - {start: [8.987, -2.945], goal: [1.07, -1.985], aggressive: true, speed: 0.85}
      - {start: [0.166, -2.053], goal: [8.966, -3.12], aggressive: false, speed: 0.701}
  - name: validation_000017_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.094, 0.0], [2.455, -0.019], [2.813, -0.076], [3.162, -0.17], [3.5, -0.3], [3.822, -0.464], [4.125, -0.662], [4.406, -0.89], [4.662, -1.146], [4.916, -1.407], [5.191, -1.645], [5.485, -1.859], [5.795, -2.048], [6.121, -2.21], [6.459, -2.344], [6.807, -2.449], [7.163, -2.525], [7.524, -2.571], [7.887, -2.586], [9.226, -2.586]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000017]
    static_positions: [[4.731, -1.249], [3.398, -1.77], [3.538, 0.674], [2.916, 1.165]]
    start_offset: [-0.437, -0.23]
  - name: validation_000018_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 4.667, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000018]
    walkers:
      - {start: [2.115, -4.024], goal: [-1.982, 0.46], via: [[2.6, -3.085], [2.694, -2.063], [2.384, -1.053], [1.737, -0.257], [0.809, 0.249]], aggressive: true, speed: 0.603}
      - {start: [2.76, -4.608], goal: [-1.945, 1.329], via: [[3.43, -3.344], [3.563, -2.024], [3.156, -0.652], [2.327, 0.383], [1.075, 1.077], [-0.135, 1.251]], aggressive: false, speed: 0.603}
      - {start: [3.389, -5.211], goal: [-1.907, 2.198], via: [[4.255, -3.623], [4.433, -2.003], [3.935, -0.265], [2.925, 1.014], [1.35, 1.902], [-0.085, 2.12]], aggressive: false, speed: 0.603}
  - name: validation_000019_straight_corridor
    group: straight
    path: {type: straight, length: 14.291}
    static: 16
    regular: 0
    aggressive: 0
    seeds: [20000000019]
    static_positions: [[4.315, 1.478], [4.716, -1.519], [5.492, -1.512], [5.916, 1.483], [6.315, -1.544], [6.68, 1.48], [7.078, -1.506], [7.5, 1.535], [8.064, -1.59], [8.326, 1.549], [9.283, 1.524], [9.602, -1.55], [10.465, -1.484], [10.772, 1.569], [11.624, 1.659], [12.033, -1.493]]
  - name: validation_000020_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.908, 0.0], [3.297, -0.015], [3.683, -0.06], [4.064, -0.135], [4.439, -0.24], [4.804, -0.373], [5.158, -0.534], [5.499, -0.721], [5.823, -0.935], [6.131, -1.173], [6.419, -1.435], [6.685, -1.718], [6.929, -2.021], [7.149, -2.341], [7.343, -2.678], [7.511, -3.029], [8.098, -4.392], [8.263, -4.732], [8.458, -5.057], [8.681, -5.362], [8.931, -5.647], [9.205, -5.908], [9.501, -6.143], [9.818, -6.351], [10.151, -6.53], [10.499, -6.679], [10.859, -6.796], [11.228, -6.88], [11.603, -6.93], [11.981, -6.947], [14.082, -6.947]]}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [20000000020]
    static_positions: [[5.663, 0.711], [4.949, -1.938], [6.942, -0.09], [5.635, -2.439], [8.025, -1.327], [6.114, -3.133], [8.652, -2.457], [6.464, -4.118], [9.22, -3.619], [6.956, -5.193]]
    start_offset: [-0.422, -0.463]
  - name: validation_000021_straight_crowd
    group: straight
    path: {type: straight, length: 5.825}
    static: 0
    regular: 4
    aggressive: 0
    seeds: [20000000021]
    crowd_center: [3.063, -0.253]
    crowd_radius: 3.875
  - name: validation_000022_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.007, 0.0], [4.257, 4.994], [2.326, 10.545]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [20000000022]
    static_positions: [[5.517, 1.759], [2.782, 2.359], [5.547, 2.904], [2.916, 3.572], [5.58, 4.082], [2.924, 4.513], [5.517, 5.639], [5.159, 6.618]]
    start_offset: [0.13, -0.037]
  - name: validation_000023_scurve_empty
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.214, 0.0], [1.58, 0.023], [1.941, 0.093], [2.289, 0.207], [2.621, 0.365], [2.93, 0.563], [3.211, 0.798], [4.014, 1.563], [4.288, 1.804], [4.579, 2.024], [4.886, 2.221], [5.208, 2.394], [5.541, 2.543], [5.885, 2.665], [6.237, 2.761], [6.595, 2.83], [6.958, 2.872], [7.322, 2.885], [9.717, 2.885]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000023]
    start_offset: [-0.309, -0.268]
  - name: validation_000024_straight_corridor
    group: straight
    path: {type: straight, length: 12.732}
    static: 10
    regular: 0
    aggressive: 0
    seeds: [20000000024]
    static_positions: [[5.152, 1.432], [5.769, -1.492], [6.128, 1.305], [6.752, -1.446], [7.202, 1.393], [7.808, -1.421], [8.342, 1.456], [8.775, -1.4], [9.302, 1.405], [9.852, -1.438]]
  - name: validation_000025_straight_head_on_group
    group: straight
    path: {type: straight, length: 11.49}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000025]
    walkers:
      - {start: [8.343, -0.348], goal: [-2.0, -0.348], aggressive: false, speed: 0.99}
      - {start: [8.366, -1.318], goal: [-2.0, -1.318], aggressive: false, speed: 0.99}
      - {start: [8.464, -2.287], goal: [-2.0, -2.287], aggressive: false, speed: 0.99}
  - name: validation_000026_straight_head_on_group
    group: straight
    path: {type: straight, length: 13.342}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000026]
    start_offset: [-0.235, 0.164]
    walkers:
      - {start: [5.426, 0.369], goal: [-2.0, 0.369], aggressive: false, speed: 0.708}
      - {start: [5.64, 1.239], goal: [-2.0, 1.239], aggressive: false, speed: 0.708}
  - name: validation_000027_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.729, 0.0], [7.285, 1.833], [8.003, -2.502], [10.756, -4.674]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000027]
    static_positions: [[4.619, 0.678], [10.106, 0.052], [8.954, -4.683]]
    start_offset: [0.471, 0.256]
  - name: validation_000028_circle_head_on
    group: circle
    path: {type: circle, diameter: 7.962, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000028]
    start_offset: [-0.158, 0.447]
    walkers:
      - {start: [-0.025, -7.642], goal: [-2.007, -0.268], via: [[0.855, -7.541], [1.686, -7.232], [2.429, -6.721], [3.016, -6.056], [3.426, -5.271], [3.636, -4.41], [3.633, -3.523], [3.417, -2.664], [2.991, -1.868], [2.395, -1.212], [1.659, -0.718], [0.827, -0.415]], aggressive: false, speed: 0.614}
      - {start: [0.945, -8.022], goal: [-1.995, 0.22], via: [[1.886, -7.678], [2.724, -7.111], [3.4, -6.36], [3.874, -5.467], [4.119, -4.486], [4.119, -3.475], [3.875, -2.494], [3.405, -1.608], [2.729, -0.855], [1.892, -0.288], [0.943, 0.06]], aggressive: true, speed: 0.701}
  - name: validation_000029_circle_groups
    group: circle
    path: {type: circle, diameter: 8.208, clockwise: true}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000029]
    static_positions: [[-5.01, -6.273], [-4.018, -6.386], [-4.523, -5.467], [3.404, -7.999], [2.295, -8.038], [2.826, -8.96]]
  - name: validation_000030_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 9.172, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000030]
    start_offset: [0.414, -0.384]
    walkers:
      - {start: [-1.174, 9.274], goal: [-1.994, -0.291], via: [[-0.158, 9.416], [0.865, 9.341], [1.84, 9.056], [2.742, 8.566], [3.52, 7.898], [4.14, 7.08], [4.573, 6.15], [4.8, 5.149], [4.811, 4.123], [4.605, 3.118], [4.197, 2.188], [3.596, 1.356], [2.833, 0.67], [1.942, 0.161], [0.964, -0.15]], aggressive: true, speed: 0.836}
      - {start: [-1.405, 10.21], goal: [-1.973, -1.256], via: [[-0.181, 10.381], [1.052, 10.288], [2.188, 9.955], [3.276, 9.369], [4.216, 8.566], [4.963, 7.581], [5.486, 6.461], [5.759, 5.255], [5.77, 4.019], [5.519, 2.809], [5.043, 1.725], [4.321, 0.721], [3.403, -0.107], [2.331, -0.722], [1.153, -1.096]], aggressive: true, speed: 0.836}
  - name: validation_000031_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.783, 0.0], [3.142, 0.017], [3.497, 0.068], [3.846, 0.152], [4.186, 0.268], [4.513, 0.417], [4.824, 0.595], [5.118, 0.802], [5.39, 1.036], [5.639, 1.294], [6.933, 2.769], [7.205, 3.054], [7.501, 3.314], [7.817, 3.549], [8.152, 3.756], [8.503, 3.933], [8.869, 4.08], [9.245, 4.196], [9.63, 4.279], [10.021, 4.329], [10.414, 4.346], [12.106, 4.346]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000031]
    static_positions: [[5.341, -0.803], [6.399, -0.659], [10.189, 2.438], [10.8, 4.415], [8.05, 6.305]]
    start_offset: [-0.49, -0.037]
  - name: validation_000032_straight_corridor
    group: straight
    path: {type: straight, length: 5.855}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000032]
    static_positions: [[1.508, 1.636], [2.018, -1.504], [2.707, 1.63], [3.343, -1.62], [3.917, 1.558], [4.51, -1.604]]
  - name: validation_000033_straight_head_on
    group: straight
    path: {type: straight, length: 11.627}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000033]
    start_offset: [0.276, 0.106]
    walkers:
      - {start: [11.203, -0.331], goal: [-2.0, -0.331], aggressive: true, speed: 0.724}
      - {start: [4.11, 0.237], goal: [-2.0, 0.237], aggressive: true, speed: 0.983}
  - name: validation_000034_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.222, 0.0], [1.6, -0.016], [1.975, -0.063], [2.344, -0.142], [2.706, -0.252], [3.057, -0.391], [3.396, -0.559], [3.719, -0.755], [4.024, -0.978], [4.31, -1.225], [4.574, -1.496], [4.814, -1.787], [5.029, -2.098], [5.251, -2.414], [5.505, -2.706], [5.786, -2.971], [6.093, -3.207], [6.421, -3.41], [6.769, -3.58], [7.132, -3.713], [7.506, -3.809], [7.888, -3.868], [8.274, -3.887], [10.779, -3.887]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000034]
    walkers:
      - {start: [4.424, -1.626], goal: [-2.0, -0.198], via: [[3.814, -1.07], [3.097, -0.632], [2.32, -0.343], [1.494, -0.21]], aggressive: false, speed: 0.847}
      - {start: [14.033, -4.099], goal: [-2.0, -0.212], via: [[8.23, -4.097], [7.234, -3.958], [6.293, -3.576], [5.476, -2.97], [4.254, -1.472], [3.546, -0.898], [2.715, -0.484], [1.831, -0.259]], aggressive: true, speed: 0.811}
  - name: validation_000035_polyline_corridor
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.527, 0.0], [4.277, 3.432]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000035]
    static_positions: [[1.074, 1.58], [1.49, -1.503], [1.907, 1.538], [5.397, 1.34]]
  - name: validation_000036_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.504, 0.0], [1.897, -0.019], [2.287, -0.075], [2.669, -0.167], [3.042, -0.296], [3.4, -0.459], [3.741, -0.656], [4.062, -0.884], [4.36, -1.141], [4.632, -1.426], [4.876, -1.735], [5.089, -2.066], [5.271, -2.416], [5.418, -2.781], [5.529, -3.159], [5.605, -3.545], [5.643, -3.937], [5.644, -4.331], [5.608, -4.723], [5.369, -6.421], [5.328, -6.817], [5.314, -7.214], [5.33, -7.612], [5.373, -8.007], [5.445, -8.399], [5.544, -8.784], [5.671, -9.161], [5.824, -9.528], [6.002, -9.884], [6.206, -10.225], [6.433, -10.552], [6.683, -10.861], [6.955, -11.152], [7.246, -11.423], [7.556, -11.672], [7.883, -11.899], [8.226, -12.101], [8.582, -12.279], [8.949, -12.431], [9.327, -12.556], [9.712, -12.655], [10.104, -12.725], [10.499, -12.768], [10.897, -12.782], [12.844, -12.782]]}
    static: 0
    regular: 3
    aggressive: 0
    seeds: [20000000036]
    crowd_center: [5.049, -3.212]
    crowd_radius: 4.237
    start_offset: [0.03, -0.375]
  - name: validation_000037_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.74, 0.0], [8.191, 3.401], [9.017, 8.053], [13.293, 10.637]]}
    static: 12
    regular: 4
    aggressive: 0
    seeds: [20000000037]
    static_positions: [[4.744, 2.603], [6.97, 0.697], [5.684, 3.19], [7.801, 1.337], [9.951, 4.838], [7.208, 5.867], [10.167, 5.904], [7.316, 7.024], [10.741, 6.721], [11.656, 7.37], [4.573, -0.74], [5.13, 0.14]]
    crowd_center: [8.163, 7.205]
    crowd_radius: 4.071
    start_offset: [-0.457, 0.114]
    walkers:
      - {start: [11.379, 9.569], goal: [-1.5, 0.075], via: [[9.727, 8.57], [8.925, 7.963], [8.25, 4.162], [7.973, 3.329], [4.139, 0.399], [3.325, 0.075]], aggressive: false, speed: 0.696}
  - name: validation_000038_straight_head_on
    group: straight
    path: {type: straight, length: 6.305}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000038]
    start_offset: [0.14, 0.319]
    walkers:
      - {start: [4.4, 0.057], goal: [-2.0, 0.057], aggressive: false, speed: 0.756}
      - {start: [5.9, 0.069], goal: [-2.0, 0.069], aggressive: false, speed: 0.667}
  - name: validation_000039_circle_standing
    group: circle
    path: {type: circle, diameter: 5.586, clockwise: true}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000039]
    static_positions: [[2.774, -2.579], [1.423, -2.233], [-1.586, -5.205], [-2.743, -2.763]]
  - name: validation_000040_straight_groups
    group: straight
    path: {type: straight, length: 9.742}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000040]
    static_positions: [[5.303, 2.754], [5.118, 1.667], [3.92, 1.002], [4.752, 0.358]]
  - name: validation_000041_straight_head_on
    group: straight
    path: {type: straight, length: 5.712}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000041]
    start_offset: [0.179, 0.131]
    walkers:
      - {start: [5.956, -0.082], goal: [-2.0, -0.082], aggressive: false, speed: 0.767}
      - {start: [5.111, -0.371], goal: [-2.0, -0.371], aggressive: false, speed: 0.891}
  - name: validation_000042_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.845, 0.0], [8.628, -1.856], [10.925, 1.418], [12.944, -2.639]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000042]
    static_positions: [[4.609, -0.419], [3.936, -1.257], [4.856, -1.936], [5.526, -1.034]]
    start_offset: [-0.216, -0.242]
  - name: validation_000043_circle_mixed
    group: circle
    path: {type: circle, diameter: 4.535, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000043]
    start_offset: [-0.225, -0.409]
    walkers:
      - {start: [-2.048, 3.494], goal: [-1.993, -0.209], via: [[-1.364, 4.225], [-0.443, 4.612], [0.557, 4.589], [1.451, 4.163], [2.099, 3.402], [2.38, 2.442], [2.243, 1.451], [1.719, 0.611], [0.889, 0.053], [-0.086, -0.125]], aggressive: true, speed: 0.69}
      - {start: [-2.897, 3.949], goal: [-1.95, -1.171], via: [[-1.936, 5.0], [-0.626, 5.558], [0.797, 5.521], [2.001, 4.954], [2.936, 3.88], [3.34, 2.514], [3.141, 1.104], [2.441, -0.027], [1.267, -0.833], [-0.04, -1.087]], aggressive: true, speed: 0.69}
      - {start: [0.567, 4.259], goal: [-2.007, 0.106], via: [[1.32, 3.863], [1.852, 3.198], [2.07, 2.357], [1.93, 1.517], [1.466, 0.804], [0.738, 0.331], [-0.121, 0.189]], aggressive: true, speed: 0.861}
      - {start: [2.204, 2.18], goal: [1.501, -0.007], via: [[2.053, 3.078], [1.546, 3.841], [0.779, 4.331], [-0.121, 4.471], [-1.005, 4.232], [-1.712, 3.658], [-2.128, 2.849], [-2.182, 1.934], [-1.86, 1.082], [-1.223, 0.432], [-0.378, 0.093]], aggressive: false, speed: 0.541}
      - {start: [1.414, 3.986], goal: [1.5, -0.026], via: [[0.616, 4.406], [-0.286, 4.476], [-1.137, 4.18], [-1.803, 3.573], [-2.174, 2.747], [-2.185, 1.846], [-1.84, 1.013], [-1.188, 0.386], [-0.344, 0.069]], aggressive: false, speed: 0.596}
  - name: validation_000044_straight_groups
    group: straight
    path: {type: straight, length: 10.139}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000044]
    static_positions: [[5.586, 0.109], [5.894, 1.31], [3.897, -1.64], [3.044, -1.009]]
  - name: validation_000045_straight_crowd
    group: straight
    path: {type: straight, length: 9.417}
    static: 0
    regular: 2
    aggressive: 3
    seeds: [20000000045]
    crowd_center: [5.929, -0.547]
    crowd_radius: 3.771
    start_offset: [0.362, 0.297]
  - name: validation_000046_circle_standing
    group: circle
    path: {type: circle, diameter: 6.801, clockwise: true}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000046]
    static_positions: [[2.495, -7.305], [-3.311, -2.816], [-1.645, -6.543], [2.457, -3.007], [-1.763, -4.649]]
  - name: validation_000047_straight_groups
    group: straight
    path: {type: straight, length: 11.827}
    static: 11
    regular: 0
    aggressive: 0
    seeds: [20000000047]
    static_positions: [[9.611, -1.567], [8.722, -1.169], [8.296, -2.215], [9.326, -2.537], [6.975, 0.873], [7.954, 0.787], [8.165, 1.833], [6.962, 1.953], [4.74, -1.429], [4.94, -2.466], [5.936, -1.869]]
  - name: validation_000048_straight_standing
    group: straight
    path: {type: straight, length: 7.242}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000048]
    static_positions: [[4.184, -1.936], [2.037, 0.17], [5.924, -2.378], [4.136, 1.793]]
  - name: validation_000049_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.922, 0.0], [7.272, -4.094]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000049]
    static_positions: [[6.57, -0.995], [4.887, -3.195]]
  - name: validation_000050_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.09, 0.0], [8.413, 3.123]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [20000000050]
    static_positions: [[4.476, 2.761], [5.582, 2.518], [5.811, 3.529], [4.773, 3.739], [2.361, -1.842], [2.998, -2.767], [3.7, -2.065], [3.179, -1.332]]
  - name: validation_000051_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.017, 0.0], [2.376, 0.026], [2.728, 0.102], [3.066, 0.228], [3.382, 0.401], [3.67, 0.617], [3.925, 0.872], [4.141, 1.16], [4.313, 1.477], [4.439, 1.814], [5.031, 3.836], [5.155, 4.213], [5.305, 4.582], [5.48, 4.939], [5.678, 5.284], [5.899, 5.614], [6.142, 5.929], [6.406, 6.227], [6.689, 6.506], [6.99, 6.766], [7.309, 7.004], [7.642, 7.22], [7.99, 7.414], [8.35, 7.583], [8.72, 7.728], [9.099, 7.847], [9.486, 7.94], [9.878, 8.007], [10.274, 8.047], [10.671, 8.061], [13.484, 8.061]]}
    static: 0
    regular: 3
    aggressive: 3
    seeds: [20000000051]
    crowd_center: [4.717, 1.995]
    crowd_radius: 4.528
  - name: validation_000052_circle_crossing
    group: circle
    path: {type: circle, diameter: 9.628, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000052]
    start_offset: [0.093, -0.5]
    walkers:
      - {start: [-7.996, -4.063], goal: [-1.095, -3.378], aggressive: false, speed: 0.753}
      - {start: [-0.055, -3.259], goal: [-7.998, -4.046], aggressive: true, speed: 0.938}
      - {start: [-10.092, -4.133], goal: [-1.108, -3.242], aggressive: false, speed: 0.841}
      - {start: [-8.529, -2.047], goal: [-0.285, -3.574], aggressive: true, speed: 0.723}
      - {start: [0.452, -4.274], goal: [-8.63, -2.591], aggressive: true, speed: 0.735}
      - {start: [-10.299, -2.241], goal: [-0.379, -4.079], aggressive: false, speed: 0.953}
      - {start: [2.108, -4.694], goal: [-8.65, -2.701], aggressive: false, speed: 0.863}
  - name: validation_000053_straight_crossing
    group: straight
    path: {type: straight, length: 5.468}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000053]
    start_offset: [-0.45, 0.084]
    walkers:
      - {start: [3.352, 2.999], goal: [2.145, -2.974], aggressive: false, speed: 0.923}
      - {start: [1.728, -3.518], goal: [3.057, 3.059], aggressive: true, speed: 0.749}
      - {start: [3.501, 4.226], goal: [2.05, -2.955], aggressive: true, speed: 0.895}
      - {start: [5.507, 4.077], goal: [1.336, -4.246], aggressive: false, speed: 0.981}
      - {start: [0.901, -5.075], goal: [5.491, 4.085], aggressive: true, speed: 0.828}
      - {start: [6.468, 5.689], goal: [1.459, -4.308], aggressive: false, speed: 0.747}
      - {start: [-0.351, -6.541], goal: [5.078, 4.292], aggressive: true, speed: 0.73}
  - name: validation_000054_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.506, -3.711]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000054]
    static_positions: [[3.132, -2.137], [2.82, 1.764], [5.995, -1.154]]
    start_offset: [-0.408, 0.072]
  - name: validation_000055_circle_crossing
    group: circle
    path: {type: circle, diameter: 7.984, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000055]
    start_offset: [-0.43, 0.288]
    walkers:
      - {start: [-7.549, -1.512], goal: [-0.053, -4.89], aggressive: false, speed: 0.954}
      - {start: [0.93, -5.341], goal: [-7.553, -1.519], aggressive: false, speed: 0.951}
      - {start: [-2.82, 2.994], goal: [-1.199, -3.82], aggressive: false, speed: 0.863}
      - {start: [-0.556, -4.735], goal: [-2.417, 3.09], aggressive: false, speed: 0.712}
      - {start: [-3.084, 5.067], goal: [-0.983, -3.768], aggressive: true, speed: 0.846}
  - name: validation_000056_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.718, 0.0], [2.093, -0.012], [2.466, -0.05], [2.836, -0.112], [3.201, -0.198], [3.56, -0.308], [3.91, -0.442], [4.251, -0.599], [4.58, -0.778], [4.897, -0.978], [5.2, -1.199], [5.488, -1.44], [5.759, -1.699], [6.012, -1.976], [6.247, -2.268], [7.881, -4.454], [8.129, -4.758], [8.402, -5.04], [8.698, -5.298], [9.014, -5.531], [9.349, -5.736], [9.7, -5.911], [10.065, -6.057], [10.44, -6.171], [10.824, -6.254], [11.214, -6.303], [11.606, -6.32], [14.356, -6.32]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000056]
    walkers:
      - {start: [9.357, -2.481], goal: [12.443, -10.459], aggressive: false, speed: 0.945}
      - {start: [12.871, -11.241], goal: [9.466, -2.439], aggressive: false, speed: 0.904}
      - {start: [8.59, -0.884], goal: [12.313, -10.509], aggressive: false, speed: 0.91}
  - name: validation_000057_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.701, 0.0], [4.845, 5.75], [8.489, 4.099]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000057]
    static_positions: [[1.193, 1.673], [1.643, -1.583], [2.113, 1.636]]
    walkers:
      - {start: [9.968, 3.847], goal: [-2.0, 0.381], via: [[5.469, 5.886], [4.451, 5.219], [4.327, 0.281]], aggressive: false, speed: 0.791}
  - name: validation_000058_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.789, 0.0], [7.36, -3.32]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000058]
    static_positions: [[7.832, -0.557], [7.235, -1.603]]
  - name: validation_000059_circle_groups
    group: circle
    path: {type: circle, diameter: 7.346, clockwise: false}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000059]
    static_positions: [[-1.417, 3.971], [-2.003, 3.029], [-1.279, 2.495], [-0.579, 3.272], [-0.684, 9.443], [0.041, 8.804]]
  - name: validation_000060_straight_head_on
    group: straight
    path: {type: straight, length: 8.81}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000060]
    walkers:
      - {start: [10.31, 0.093], goal: [-2.0, 0.093], aggressive: false, speed: 0.745}
      - {start: [9.341, 0.219], goal: [-2.0, 0.219], aggressive: true, speed: 0.784}
      - {start: [11.388, -0.179], goal: [-2.0, -0.179], aggressive: false, speed: 0.693}
  - name: validation_000061_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.255, 0.0], [7.04, 3.253]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000061]
    start_offset: [-0.246, -0.122]
  - name: validation_000062_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [2.947, 4.764]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000062]
    start_offset: [-0.119, -0.098]
    walkers:
      - {start: [3.359, 2.415], goal: [2.521, 6.206], aggressive: false, speed: 0.33}
      - {start: [3.445, -0.111], goal: [2.732, 6.253], via: [[4.015, 0.45]], aggressive: false, speed: 0.578}
  - name: validation_000063_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 7.135, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000063]
    start_offset: [-0.273, -0.266]
    walkers:
      - {start: [0.604, -7.434], goal: [-1.989, 0.403], via: [[1.626, -7.127], [2.526, -6.555], [3.239, -5.762], [3.712, -4.806], [3.909, -3.757], [3.82, -2.714], [3.447, -1.714], [2.818, -0.853], [1.98, -0.193], [0.995, 0.217]], aggressive: false, speed: 0.656}
      - {start: [0.669, -8.4], goal: [-1.962, 1.368], via: [[1.96, -8.035], [3.103, -7.332], [4.012, -6.344], [4.593, -5.215], [4.867, -3.902], [4.774, -2.563], [4.319, -1.3], [3.538, -0.209], [2.489, 0.628], [1.252, 1.147], [-0.006, 1.313]], aggressive: false, speed: 0.656}
  - name: validation_000064_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.146, 0.0], [2.537, 0.017], [2.926, 0.068], [3.309, 0.153], [3.682, 0.271], [4.044, 0.422], [4.392, 0.603], [4.722, 0.814], [5.033, 1.053], [5.322, 1.318], [5.586, 1.607], [6.19, 2.329], [6.446, 2.61], [6.726, 2.867], [7.027, 3.098], [7.347, 3.303], [7.684, 3.478], [8.035, 3.624], [8.397, 3.739], [8.768, 3.821], [9.144, 3.871], [9.524, 3.887], [11.378, 3.887]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [20000000064]
    static_positions: [[3.361, 1.705]]
  - name: validation_000065_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.149, 0.0], [1.531, 0.028], [1.905, 0.112], [2.262, 0.251], [2.594, 0.44], [2.896, 0.676], [3.159, 0.955], [3.378, 1.268], [4.624, 3.367], [4.843, 3.686], [5.1, 3.974], [5.393, 4.226], [5.716, 4.439], [6.064, 4.608], [6.43, 4.731], [6.809, 4.805], [7.195, 4.83], [9.6, 4.83]]}
    static: 1
    regular: 2
    aggressive: 2
    seeds: [20000000065]
    static_positions: [[7.583, 4.534]]
    crowd_center: [4.427, 2.571]
    crowd_radius: 3.674
    start_offset: [0.285, -0.299]
  - name: validation_000066_circle_crossing
    group: circle
    path: {type: circle, diameter: 7.646, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000066]
    start_offset: [0.327, -0.339]
    walkers:
      - {start: [-1.167, 3.447], goal: [-2.561, -2.677], aggressive: true, speed: 0.832}
      - {start: [-0.459, 4.453], goal: [-2.105, -2.781], aggressive: false, speed: 0.896}
      - {start: [0.193, 4.96], goal: [-1.595, -2.897], aggressive: false, speed: 0.828}
      - {start: [-2.501, -4.656], goal: [-0.682, 3.336], aggressive: false, speed: 0.85}
      - {start: [-0.696, 5.96], goal: [-2.656, -2.656], aggressive: false, speed: 0.818}
  - name: validation_000067_scurve_head_on
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.077, 0.0], [2.464, -0.018], [2.848, -0.072], [3.225, -0.16], [3.592, -0.284], [3.947, -0.441], [4.285, -0.63], [4.604, -0.849], [4.902, -1.097], [5.176, -1.371], [5.423, -1.67], [5.641, -1.99], [5.829, -2.329], [5.985, -2.684], [6.108, -3.051], [6.195, -3.429], [6.248, -3.813], [6.265, -4.2], [6.246, -4.587], [6.069, -6.429], [6.048, -6.814], [6.057, -7.2], [6.097, -7.583], [6.166, -7.962], [6.266, -8.334], [6.395, -8.698], [6.552, -9.049], [6.737, -9.388], [6.948, -9.71], [7.184, -10.015], [7.443, -10.3], [7.724, -10.564], [8.025, -10.805], [8.344, -11.021], [8.679, -11.211], [9.029, -11.374], [9.39, -11.509], [9.761, -11.614], [10.138, -11.69], [10.521, -11.736], [10.906, -11.751], [13.413, -11.751]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000067]
    start_offset: [0.398, 0.001]
    walkers:
      - {start: [6.339, -7.847], goal: [-2.0, 0.191], via: [[6.241, -6.926], [6.45, -4.06], [6.307, -3.071], [5.945, -2.146], [5.384, -1.323], [4.64, -0.644], [3.774, -0.157], [2.81, 0.126]], aggressive: true, speed: 0.982}
      - {start: [13.964, -11.894], goal: [-2.0, -0.143], via: [[10.101, -11.828], [9.142, -11.569], [8.256, -11.131], [7.474, -10.526], [6.822, -9.777], [6.337, -8.919], [6.027, -7.985], [5.909, -7.0], [6.118, -4.126], [5.995, -3.2], [5.667, -2.336], [5.15, -1.565], [4.477, -0.937], [3.669, -0.475], [2.777, -0.207]], aggressive: false, speed: 0.73}
  - name: validation_000068_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.401, 0.0], [8.822, 2.073], [8.947, -1.925]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000068]
    start_offset: [-0.156, 0.112]
  - name: validation_000069_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.945, 0.0], [2.33, 0.016], [2.713, 0.063], [3.09, 0.141], [3.459, 0.25], [3.819, 0.389], [4.166, 0.557], [4.497, 0.753], [4.812, 0.975], [5.108, 1.222], [6.39, 2.386], [6.679, 2.618], [6.995, 2.813], [7.332, 2.968], [7.686, 3.08], [8.051, 3.148], [8.421, 3.171], [10.878, 3.171]]}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000069]
    static_positions: [[8.042, 1.209], [3.455, 2.489], [5.33, 0.11], [5.864, -0.962], [6.395, 0.085]]
  - name: validation_000070_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.34, 0.0], [1.724, -0.028], [2.099, -0.11], [2.459, -0.245], [2.796, -0.43], [3.103, -0.661], [3.374, -0.934], [3.603, -1.243], [3.785, -1.581], [3.917, -1.942], [3.996, -2.319], [4.02, -2.702], [3.99, -3.085], [3.622, -5.49], [3.576, -5.879], [3.557, -6.271], [3.565, -6.663], [3.6, -7.054], [3.662, -7.442], [3.75, -7.824], [3.865, -8.199], [4.005, -8.566], [4.17, -8.922], [4.359, -9.265], [4.571, -9.595], [4.805, -9.91], [5.061, -10.208], [5.336, -10.487], [5.63, -10.747], [5.942, -10.986], [6.269, -11.202], [6.61, -11.396], [6.963, -11.566], [7.328, -11.711], [7.702, -11.831], [8.083, -11.925], [8.469, -11.992], [8.859, -12.033], [9.251, -12.046], [10.5, -12.046]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000070]
    start_offset: [-0.039, 0.199]
    walkers:
      - {start: [13.128, -12.249], goal: [-2.0, -0.203], via: [[9.278, -12.249], [8.285, -12.167], [7.324, -11.922], [6.409, -11.516], [5.582, -10.965], [4.86, -10.286], [4.261, -9.489], [3.803, -8.602], [3.502, -7.654], [3.364, -6.663], [3.396, -5.671], [3.807, -2.822], [3.706, -1.957], [3.293, -1.167], [2.627, -0.57], [1.804, -0.254]], aggressive: true, speed: 0.743}
      - {start: [13.333, -13.244], goal: [-2.0, -1.198], via: [[8.353, -13.184], [7.17, -12.919], [6.103, -12.479], [5.091, -11.843], [4.221, -11.059], [3.49, -10.13], [2.927, -9.087], [2.563, -8.006], [2.38, -6.861], [2.397, -5.654], [2.81, -2.809], [2.519, -1.793], [1.623, -1.232]], aggressive: false, speed: 0.743}
      - {start: [13.416, -14.239], goal: [-2.0, -2.193], via: [[8.312, -14.18], [6.926, -13.885], [5.71, -13.395], [4.531, -12.667], [3.528, -11.775], [2.722, -10.771], [2.065, -9.595], [1.609, -8.292], [1.392, -6.989], [1.404, -5.581], [1.816, -2.758], [1.424, -2.207]], aggressive: true, speed: 0.743}
  - name: validation_000071_straight_mixed
    group: straight
    path: {type: straight, length: 13.843}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [20000000071]
    static_positions: [[10.301, 1.507], [9.981, 0.46], [11.2, 0.108], [4.112, 1.35], [4.704, -1.372], [5.355, 1.376], [5.95, -1.38], [6.635, 1.361], [7.194, -1.336], [7.795, 1.322], [8.515, -1.383], [9.198, 1.293]]
    start_offset: [-0.202, -0.261]
  - name: validation_000072_straight_head_on_group
    group: straight
    path: {type: straight, length: 9.92}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000072]
    walkers:
      - {start: [9.953, -0.374], goal: [-2.0, -0.374], aggressive: false, speed: 0.901}
      - {start: [9.761, -1.341], goal: [-2.0, -1.341], aggressive: false, speed: 0.901}
  - name: validation_000073_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.682, 0.0], [3.079, 0.019], [3.473, 0.074], [3.859, 0.166], [4.235, 0.294], [4.598, 0.457], [4.944, 0.653], [5.269, 0.88], [5.573, 1.137], [5.851, 1.421], [7.409, 3.169], [7.655, 3.414], [7.928, 3.627], [8.226, 3.806], [8.543, 3.948], [8.874, 4.051], [9.216, 4.114], [9.562, 4.134], [12.524, 4.134]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000073]
    static_positions: [[9.808, 4.226], [6.355, 1.882], [7.364, 2.974]]
  - name: validation_000074_straight_standing
    group: straight
    path: {type: straight, length: 10.581}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [20000000074]
    static_positions: [[4.523, 0.066]]
    start_offset: [-0.141, -0.045]
  - name: validation_000075_scurve_standing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.878, 0.0], [2.255, 0.021], [2.628, 0.083], [2.991, 0.185], [3.341, 0.327], [3.673, 0.506], [3.984, 0.721], [4.269, 0.969], [5.211, 1.881], [5.49, 2.134], [5.784, 2.369], [6.093, 2.585], [6.416, 2.78], [6.75, 2.955], [7.094, 3.107], [7.448, 3.238], [7.809, 3.345], [8.177, 3.429], [8.549, 3.489], [8.924, 3.525], [9.301, 3.537], [10.354, 3.537]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [20000000075]
    static_positions: [[6.03, 3.948]]
  - name: validation_000076_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.205, 0.0], [3.581, 3.951]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000076]
    static_positions: [[5.531, 2.717], [4.647, 3.285], [4.632, 2.019], [1.399, 2.295], [2.022, 1.457], [2.619, 2.423]]
  - name: validation_000077_polyline_along
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.338, 0.0], [6.599, 3.796], [2.613, 3.346]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000077]
    walkers:
      - {start: [5.734, 0.746], goal: [1.107, 3.318], via: [[6.638, 3.468], [5.856, 3.854]], aggressive: false, speed: 0.36}
  - name: validation_000078_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.54, 0.0], [5.342, 3.225]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000078]
    static_positions: [[7.098, 0.166], [6.504, 1.068]]
    start_offset: [0.289, -0.337]
  - name: validation_000079_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.9, 0.0], [9.098, 1.51]]}
    static: 0
    regular: 3
    aggressive: 1
    seeds: [20000000079]
    crowd_center: [4.009, 0.156]
    crowd_radius: 3.602
    start_offset: [0.477, -0.437]
  - name: validation_000080_scurve_groups
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.167, 0.0], [1.552, -0.016], [1.934, -0.063], [2.311, -0.14], [2.681, -0.249], [3.041, -0.387], [3.388, -0.553], [3.72, -0.748], [4.036, -0.969], [4.332, -1.215], [4.608, -1.484], [4.86, -1.774], [5.089, -2.084], [5.291, -2.412], [5.466, -2.755], [5.612, -3.111], [6.323, -5.064], [6.47, -5.407], [6.655, -5.732], [6.874, -6.034], [7.125, -6.31], [7.405, -6.557], [7.711, -6.771], [8.039, -6.95], [8.384, -7.092], [8.743, -7.194], [9.112, -7.256], [9.485, -7.277], [11.557, -7.277]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000080]
    static_positions: [[4.632, 1.104], [3.71, 1.751], [3.146, 0.822], [4.056, 0.303]]
    start_offset: [-0.235, 0.236]
  - name: validation_000081_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 5.369, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000081]
    walkers:
      - {start: [1.022, -5.025], goal: [-2.003, -0.054], via: [[1.756, -4.54], [2.285, -3.825], [2.536, -2.982], [2.488, -2.104], [2.137, -1.286], [1.536, -0.644], [0.753, -0.243]], aggressive: true, speed: 0.935}
      - {start: [0.616, -4.215], goal: [-2.037, -0.959], via: [[1.438, -3.491], [1.611, -2.336], [1.039, -1.403], [0.48, -1.107]], aggressive: false, speed: 0.935}
      - {start: [0.223, -3.397], goal: [-2.071, -1.864], via: [[0.73, -2.836], [0.487, -2.121]], aggressive: false, speed: 0.935}
  - name: validation_000082_straight_standing
    group: straight
    path: {type: straight, length: 9.716}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000082]
    static_positions: [[5.508, -0.233], [8.178, 0.191]]
  - name: validation_000083_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.67, 0.0], [8.401, -1.738], [7.44, -4.672]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000083]
    walkers:
      - {start: [6.52, -6.581], goal: [-2.0, -0.28], via: [[8.072, -1.842], [4.838, -0.387], [3.984, -0.28]], aggressive: false, speed: 0.899}
      - {start: [5.758, -6.128], goal: [-2.0, -1.145], via: [[7.292, -1.446], [7.075, -2.384], [4.396, -1.135]], aggressive: false, speed: 0.899}
  - name: validation_000084_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.48, 0.0], [3.535, -2.84]]}
    static: 0
    regular: 4
    aggressive: 2
    seeds: [20000000084]
    crowd_center: [3.479, -0.122]
    crowd_radius: 4.229
    start_offset: [0.121, -0.082]
  - name: validation_000085_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.527, 0.0], [7.257, -3.132], [8.895, -7.24]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000085]
    start_offset: [-0.224, 0.003]
    walkers:
      - {start: [9.193, -8.413], goal: [-2.0, -0.158], via: [[7.133, -3.235], [3.528, -0.208]], aggressive: true, speed: 0.964}
      - {start: [8.316, -8.886], goal: [-2.0, -1.147], via: [[6.209, -3.6], [2.923, -0.991]], aggressive: false, speed: 0.964}
      - {start: [7.429, -9.332], goal: [-2.0, -2.136], via: [[5.31, -4.018], [2.767, -2.136]], aggressive: false, speed: 0.964}
  - name: validation_000086_straight_head_on
    group: straight
    path: {type: straight, length: 13.651}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000086]
    start_offset: [0.062, 0.329]
    walkers:
      - {start: [10.739, 0.12], goal: [-2.0, 0.12], aggressive: false, speed: 0.673}
      - {start: [15.322, 0.306], goal: [-2.0, 0.306], aggressive: true, speed: 0.675}
      - {start: [18.612, 0.352], goal: [-2.0, 0.352], aggressive: true, speed: 0.894}
  - name: validation_000087_straight_crossing
    group: straight
    path: {type: straight, length: 10.185}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000087]
    start_offset: [0.182, 0.216]
    walkers:
      - {start: [1.216, 3.797], goal: [4.288, -3.929], aggressive: false, speed: 0.795}
      - {start: [0.991, 4.964], goal: [4.496, -3.846], aggressive: false, speed: 0.959}
      - {start: [0.228, 5.916], goal: [4.163, -3.979], aggressive: false, speed: 0.857}
      - {start: [4.894, -5.842], goal: [1.081, 3.744], aggressive: false, speed: 0.835}
  - name: validation_000088_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.995, 0.0], [3.373, 5.561]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000088]
    walkers:
      - {start: [3.717, 8.494], goal: [-2.0, -0.144], via: [[3.193, 0.79], [2.83, -0.143]], aggressive: false, speed: 0.802}
      - {start: [3.193, 7.824], goal: [-2.0, 0.333], via: [[2.725, 0.942], [2.918, 0.337]], aggressive: false, speed: 0.7}
  - name: validation_000089_circle_empty
    group: circle
    path: {type: circle, diameter: 6.266, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000089]
  - name: validation_000090_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.668, 0.0], [6.954, 3.368]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000090]
    static_positions: [[6.866, 0.207], [7.363, 1.076]]
  - name: validation_000091_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.427, 0.0], [6.898, 2.177], [8.92, 5.028], [11.922, 2.943]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000091]
    static_positions: [[5.031, 3.389], [5.91, 3.702], [5.763, 4.726], [4.822, 4.491]]
    start_offset: [-0.287, -0.273]
  - name: validation_000092_straight_crossing
    group: straight
    path: {type: straight, length: 7.071}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000092]
    walkers:
      - {start: [0.538, 3.768], goal: [4.554, -3.921], aggressive: false, speed: 0.787}
      - {start: [0.357, 4.863], goal: [4.861, -3.761], aggressive: false, speed: 0.793}
      - {start: [-0.442, 5.635], goal: [4.55, -3.923], aggressive: false, speed: 0.724}
      - {start: [6.821, 4.414], goal: [3.161, -4.053], aggressive: false, speed: 0.917}
      - {start: [3.437, -5.092], goal: [7.432, 4.15], aggressive: false, speed: 0.863}
      - {start: [7.624, 5.906], goal: [3.294, -4.111], aggressive: false, speed: 0.77}
      - {start: [8.623, 6.393], goal: [3.958, -4.398], aggressive: false, speed: 0.974}
  - name: validation_000093_straight_crowd
    group: straight
    path: {type: straight, length: 7.245}
    static: 0
    regular: 1
    aggressive: 2
    seeds: [20000000093]
    crowd_center: [3.004, 0.858]
    crowd_radius: 4.58
  - name: validation_000094_circle_standing
    group: circle
    path: {type: circle, diameter: 5.971, clockwise: false}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000094]
    static_positions: [[2.79, -0.399], [2.022, 7.152], [-2.96, 3.915], [-2.05, 1.021], [-0.452, 5.998], [-4.365, 1.237]]
  - name: validation_000095_circle_mixed
    group: circle
    path: {type: circle, diameter: 8.102, clockwise: true}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [20000000095]
    static_positions: [[2.768, -3.743]]
    walkers:
      - {start: [-2.862, -1.522], goal: [-2.005, -0.182], via: [[-3.38, -2.273], [-3.702, -3.115], [-3.818, -4.009], [-3.722, -4.905], [-3.419, -5.753], [-2.917, -6.516], [-2.258, -7.13], [-1.474, -7.574], [-0.607, -7.821], [0.293, -7.859], [1.188, -7.681], [2.005, -7.301], [2.711, -6.74], [3.266, -6.03], [3.639, -5.21], [3.81, -4.313], [3.765, -3.413], [3.511, -2.549], [3.061, -1.768], [2.441, -1.114], [1.675, -0.619], [0.824, -0.322]], aggressive: false, speed: 0.944}
      - {start: [0.755, -8.224], goal: [-1.995, 0.24], via: [[1.682, -7.944], [2.529, -7.454], [3.243, -6.784], [3.778, -5.977], [4.119, -5.059], [4.241, -4.089], [4.138, -3.125], [3.816, -2.201], [3.291, -1.375], [2.597, -0.699], [1.759, -0.193], [0.829, 0.109]], aggressive: true, speed: 0.957}
  - name: validation_000096_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [3.316, 3.941]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000096]
    static_positions: [[6.548, 1.942], [5.524, 1.797]]
    start_offset: [-0.372, -0.271]
  - name: validation_000097_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.0, 0.0], [1.891, -4.254], [1.388, -9.059]]}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000097]
    static_positions: [[1.5, 1.549], [2.627, 1.5], [4.11, -3.028]]
    start_offset: [-0.295, 0.145]
    walkers:
      - {start: [1.039, -9.018], goal: [-2.0, -0.352], via: [[1.591, -4.093], [3.324, -0.572]], aggressive: true, speed: 0.724}
      - {start: [1.376, -7.344], goal: [-2.0, -0.19], via: [[1.686, -4.388], [3.414, -0.755], [3.945, -0.19]], aggressive: true, speed: 0.645}
      - {start: [0.447, -7.379], goal: [-2.0, -1.111], via: [[0.738, -4.593], [1.108, -3.332], [2.767, 0.014], [3.602, -1.111]], aggressive: false, speed: 0.645}
  - name: validation_000098_straight_standing
    group: straight
    path: {type: straight, length: 6.027}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000098]
    static_positions: [[3.226, 1.191], [3.609, 0.26], [4.399, 0.086], [3.499, 2.258]]
    start_offset: [-0.228, -0.242]
  - name: validation_000099_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.639, 0.0], [6.024, -2.131], [7.019, 1.743]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000099]
    static_positions: [[2.627, -0.991], [1.663, -1.423], [2.057, -2.386], [3.082, -2.026]]
    start_offset: [-0.02, 0.404]
  - name: validation_000100_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.54, 0.0], [3.425, -3.483], [7.821, -6.28], [5.066, -10.571]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000100]
    walkers:
      - {start: [4.558, -11.077], goal: [-2.0, -0.154], via: [[7.646, -6.267], [3.752, -3.874], [3.158, -3.057], [2.454, -0.287], [1.81, -0.154]], aggressive: false, speed: 0.705}
      - {start: [2.835, -2.148], goal: [4.051, -11.702], via: [[3.067, -3.061], [3.681, -3.934], [7.564, -6.429], [7.105, -6.945]], aggressive: false, speed: 0.63}
      - {start: [2.704, -1.338], goal: [4.113, -11.741], via: [[3.164, -3.148], [3.804, -3.926], [6.956, -5.931], [7.644, -6.24]], aggressive: false, speed: 0.389}
  - name: validation_000101_straight_crowd
    group: straight
    path: {type: straight, length: 7.526}
    static: 0
    regular: 2
    aggressive: 0
    seeds: [20000000101]
    crowd_center: [3.409, 0.863]
    crowd_radius: 3.805
  - name: validation_000102_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 6.934, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000102]
    start_offset: [0.237, -0.402]
    walkers:
      - {start: [1.775, -6.205], goal: [-2.005, -0.145], via: [[2.474, -5.594], [2.973, -4.811], [3.232, -3.919], [3.228, -2.99], [2.963, -2.1], [2.458, -1.32], [1.753, -0.715], [0.907, -0.332], [-0.025, -0.202]], aggressive: true, speed: 0.907}
      - {start: [1.223, -5.543], goal: [-2.03, -0.998], via: [[1.709, -5.166], [2.114, -4.625], [2.337, -4.051], [2.411, -3.44], [2.308, -2.772], [2.056, -2.211], [1.628, -1.688], [1.123, -1.335], [0.547, -1.12]], aggressive: false, speed: 0.907}
      - {start: [0.817, -4.792], goal: [-2.054, -1.851], via: [[1.388, -4.177], [1.557, -3.464], [1.329, -2.657], [0.371, -1.955]], aggressive: true, speed: 0.907}
  - name: validation_000103_straight_mixed
    group: straight
    path: {type: straight, length: 9.421}
    static: 4
    regular: 0
    aggressive: 5
    seeds: [20000000103]
    static_positions: [[5.358, -0.16], [5.034, -1.2], [5.026, 2.268], [7.754, 0.188]]
    crowd_center: [5.691, 0.451]
    crowd_radius: 3.884
    start_offset: [0.448, -0.149]
  - name: validation_000104_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.999, 0.0], [4.19, 5.172], [0.214, 8.331], [1.436, 12.406]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000104]
  - name: validation_000105_scurve_head_on_group
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.586, 0.0], [2.98, -0.026], [3.368, -0.106], [3.742, -0.236], [4.095, -0.414], [4.42, -0.639], [4.713, -0.905], [4.968, -1.208], [5.18, -1.542], [5.345, -1.901], [5.461, -2.279], [5.526, -2.67], [5.59, -3.331], [5.652, -3.721], [5.761, -4.1], [5.916, -4.462], [6.114, -4.803], [6.352, -5.117], [6.627, -5.399], [6.935, -5.646], [7.27, -5.853], [7.628, -6.017], [8.004, -6.136], [8.392, -6.209], [8.785, -6.233], [9.974, -6.233]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000105]
    start_offset: [-0.471, -0.242]
    walkers:
      - {start: [12.011, -6.339], goal: [-2.0, -0.106], via: [[9.085, -6.339], [8.096, -6.261], [7.155, -5.903], [6.369, -5.285], [5.799, -4.453], [5.51, -3.498], [5.396, -2.531], [5.106, -1.634], [4.542, -0.893], [3.765, -0.366], [2.867, -0.125]], aggressive: false, speed: 0.961}
      - {start: [12.165, -7.214], goal: [-2.0, -0.981], via: [[9.214, -7.214], [8.051, -7.144], [6.811, -6.716], [5.827, -5.984], [5.087, -4.989], [4.659, -3.722], [4.54, -2.73], [4.339, -2.062], [3.979, -1.567], [3.416, -1.171], [2.84, -1.002]], aggressive: false, speed: 0.961}
  - name: validation_000106_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.553, 0.0], [1.938, -0.015], [2.321, -0.06], [2.699, -0.135], [3.07, -0.239], [3.431, -0.371], [3.782, -0.531], [4.119, -0.719], [4.44, -0.931], [4.743, -1.169], [5.028, -1.429], [5.291, -1.71], [5.531, -2.012], [5.747, -2.331], [5.938, -2.665], [6.128, -2.978], [6.359, -3.262], [6.627, -3.511], [6.926, -3.722], [7.25, -3.891], [7.595, -4.013], [7.954, -4.088], [8.319, -4.113], [10.933, -4.113]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000106]
    static_positions: [[1.031, 1.631], [1.556, -1.628], [2.284, 1.677], [3.351, 1.119]]
  - name: validation_000107_straight_head_on
    group: straight
    path: {type: straight, length: 6.227}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000107]
    walkers:
      - {start: [10.071, 0.214], goal: [-2.0, 0.214], aggressive: false, speed: 0.813}
  - name: validation_000108_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.54, 0.0], [4.944, -4.128], [2.633, -7.964]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000108]
    walkers:
      - {start: [6.286, -7.954], goal: [0.822, -5.026], aggressive: true, speed: 0.937}
      - {start: [7.453, -7.679], goal: [1.197, -4.326], aggressive: true, speed: 0.844}
      - {start: [7.817, -8.559], goal: [1.773, -3.276], aggressive: false, speed: 0.921}
      - {start: [0.671, -3.074], goal: [6.31, -8.004], aggressive: false, speed: 0.835}
      - {start: [8.347, -9.358], goal: [1.606, -3.466], aggressive: false, speed: 0.894}
  - name: validation_000109_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.222, 0.0], [2.606, -0.021], [2.985, -0.083], [3.355, -0.186], [3.712, -0.328], [4.051, -0.508], [4.369, -0.723], [4.662, -0.972], [4.926, -1.251], [5.185, -1.513], [5.478, -1.736], [5.801, -1.915], [6.145, -2.045], [6.505, -2.124], [6.873, -2.151], [7.876, -2.151]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000109]
    start_offset: [-0.346, -0.199]
    walkers:
      - {start: [6.362, 1.837], goal: [2.482, -3.456], aggressive: false, speed: 0.778}
      - {start: [1.767, -4.156], goal: [6.231, 1.933], aggressive: false, speed: 0.859}
      - {start: [7.854, 3.189], goal: [2.808, -3.695], aggressive: false, speed: 0.856}
  - name: validation_000110_polyline_head_on
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.808, 0.0], [7.395, -1.771], [7.514, 3.671], [3.239, 4.525]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000110]
    start_offset: [-0.33, 0.38]
    walkers:
      - {start: [7.539, 1.281], goal: [-2.0, -0.077], via: [[7.47, -1.687], [6.544, -1.437], [3.885, -0.126]], aggressive: true, speed: 0.77}
      - {start: [5.977, -0.821], goal: [-2.0, 0.224], via: [[4.36, -0.023], [3.41, 0.224]], aggressive: false, speed: 0.813}
  - name: validation_000111_straight_crossing
    group: straight
    path: {type: straight, length: 9.329}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000111]
    start_offset: [0.264, -0.123]
    walkers:
      - {start: [8.946, 3.151], goal: [6.129, -3.462], aggressive: true, speed: 0.844}
      - {start: [8.522, 4.263], goal: [5.369, -3.139], aggressive: true, speed: 0.806}
      - {start: [9.089, 4.953], goal: [5.6, -3.237], aggressive: false, speed: 0.958}
      - {start: [4.53, -5.575], goal: [8.355, 3.403], aggressive: true, speed: 0.842}
      - {start: [2.259, 4.518], goal: [3.199, -4.482], aggressive: false, speed: 0.882}
      - {start: [1.598, 5.46], goal: [2.643, -4.54], aggressive: true, speed: 0.784}
      - {start: [1.814, 6.494], goal: [2.962, -4.506], aggressive: false, speed: 0.796}
      - {start: [2.912, -7.545], goal: [1.659, 4.455], aggressive: false, speed: 0.868}
  - name: validation_000112_circle_along
    group: circle
    path: {type: circle, diameter: 8.792, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000112]
    start_offset: [-0.239, 0.071]
    walkers:
      - {start: [3.807, -2.359], goal: [1.501, -0.043], via: [[4.162, -3.246], [4.313, -4.189], [4.253, -5.143], [3.985, -6.06], [3.522, -6.895], [2.884, -7.611], [2.106, -8.166], [1.225, -8.537], [0.285, -8.705], [-0.67, -8.662], [-1.591, -8.41], [-2.435, -7.962], [-3.16, -7.34], [-3.732, -6.57], [-4.118, -5.696], [-4.303, -4.759], [-4.277, -3.804], [-4.042, -2.878], [-3.61, -2.026], [-3.0, -1.29], [-2.244, -0.706], [-1.374, -0.302], [-0.44, -0.1]], aggressive: false, speed: 0.671}
  - name: validation_000113_straight_standing
    group: straight
    path: {type: straight, length: 12.063}
    static: 5
    regular: 0
    aggressive: 0
    seeds: [20000000113]
    static_positions: [[4.729, 0.115], [10.804, 0.116], [2.095, 2.172], [2.285, -0.155], [8.558, 1.441]]
    start_offset: [-0.153, 0.296]
  - name: validation_000114_straight_corridor
    group: straight
    path: {type: straight, length: 12.777}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [20000000114]
    static_positions: [[6.828, 1.504], [7.238, -1.674], [7.674, 1.479], [8.073, -1.681], [8.55, 1.534], [9.052, -1.572], [9.44, 1.526], [9.927, -1.533], [10.358, 1.535], [10.885, -1.541], [11.315, 1.524], [11.691, -1.5]]
  - name: validation_000115_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.03, 0.0], [4.677, 5.62]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000115]
    walkers:
      - {start: [3.036, -0.019], goal: [4.867, 7.108], via: [[3.939, -0.019], [4.144, 0.829]], aggressive: false, speed: 0.433}
      - {start: [3.922, 1.271], goal: [4.598, 7.139], aggressive: true, speed: 0.499}
      - {start: [1.235, 4.061], goal: [7.545, 2.581], aggressive: false, speed: 0.7}
      - {start: [8.331, 3.185], goal: [1.41, 4.807], aggressive: false, speed: 0.962}
      - {start: [0.072, 4.597], goal: [7.604, 2.831], aggressive: true, speed: 0.887}
      - {start: [-0.424, 5.231], goal: [7.719, 3.322], aggressive: false, speed: 0.701}
      - {start: [-1.549, 5.375], goal: [7.692, 3.209], aggressive: false, speed: 0.867}
      - {start: [10.683, 2.22], goal: [1.318, 4.415], aggressive: true, speed: 0.716}
      - {start: [-2.511, 4.578], goal: [7.465, 2.239], aggressive: false, speed: 0.73}
  - name: validation_000116_circle_standing
    group: circle
    path: {type: circle, diameter: 5.58, clockwise: true}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000116]
    static_positions: [[-0.945, -2.229], [-2.643, -2.221], [0.294, -2.542]]
    start_offset: [0.094, -0.382]
  - name: validation_000117_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.955, 0.0], [3.339, -0.015], [3.721, -0.058], [4.098, -0.131], [4.468, -0.232], [4.83, -0.361], [5.181, -0.516], [5.519, -0.699], [5.842, -0.906], [6.148, -1.137], [6.436, -1.391], [6.704, -1.666], [6.951, -1.96], [7.174, -2.273], [7.373, -2.601], [7.546, -2.944], [7.693, -3.298], [8.053, -4.27], [8.203, -4.634], [8.378, -4.986], [8.578, -5.325], [8.801, -5.648], [9.048, -5.955], [9.315, -6.243], [9.603, -6.512], [9.908, -6.759], [10.231, -6.983], [10.569, -7.185], [10.921, -7.361], [11.284, -7.512], [11.657, -7.636], [12.038, -7.734], [12.425, -7.804], [12.816, -7.846], [13.209, -7.86], [14.575, -7.86]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000117]
    walkers:
      - {start: [12.499, -2.738], goal: [7.419, -10.763], aggressive: false, speed: 0.809}
      - {start: [6.646, -11.319], goal: [12.199, -2.548], aggressive: false, speed: 0.942}
      - {start: [13.606, -1.348], goal: [7.581, -10.866], aggressive: false, speed: 0.883}
      - {start: [13.757, -0.398], goal: [7.259, -10.662], aggressive: false, speed: 0.894}
      - {start: [14.505, 0.173], goal: [7.535, -10.836], aggressive: false, speed: 0.884}
      - {start: [5.174, -14.568], goal: [12.617, -2.813], aggressive: false, speed: 0.943}
      - {start: [15.218, 1.812], goal: [7.304, -10.69], aggressive: false, speed: 0.921}
  - name: validation_000118_straight_mixed
    group: straight
    path: {type: straight, length: 7.575}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000118]
    static_positions: [[5.169, 0.637], [4.215, 1.338], [4.2, 0.111]]
    start_offset: [0.472, -0.363]
  - name: validation_000119_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.385, 0.0], [8.058, -2.065], [6.228, -6.625]]}
    static: 6
    regular: 0
    aggressive: 0
    seeds: [20000000119]
    static_positions: [[2.137, 1.445], [2.707, -1.392], [3.185, 1.432], [3.659, -1.389], [9.562, -5.623], [8.44, -5.909]]
  - name: validation_000120_circle_head_on
    group: circle
    path: {type: circle, diameter: 7.141, clockwise: true}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000120]
    walkers:
      - {start: [3.661, -2.827], goal: [-1.995, 0.222], via: [[3.32, -1.858], [2.727, -1.018], [1.929, -0.371], [0.984, 0.034], [-0.026, 0.167]], aggressive: false, speed: 0.999}
  - name: validation_000121_straight_along
    group: straight
    path: {type: straight, length: 10.219}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000121]
    start_offset: [0.468, -0.392]
    walkers:
      - {start: [6.155, -0.019], goal: [11.719, -0.019], aggressive: false, speed: 0.329}
      - {start: [5.058, -0.142], goal: [11.719, -0.142], aggressive: false, speed: 0.478}
      - {start: [3.953, 0.194], goal: [11.719, 0.194], aggressive: false, speed: 0.646}
  - name: validation_000122_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.118, 0.0], [6.742, 1.267]]}
    static: 7
    regular: 0
    aggressive: 0
    seeds: [20000000122]
    static_positions: [[1.413, 1.472], [2.03, -1.498], [2.609, 1.479], [3.336, -1.494], [3.968, 1.449], [5.187, -1.032], [6.434, -0.59]]
    walkers:
      - {start: [5.298, 0.313], goal: [-2.0, -0.231], via: [[4.475, -0.084], [3.484, -0.231]], aggressive: false, speed: 0.646}
  - name: validation_000123_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.205, 0.0], [3.467, 3.829]]}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000123]
    static_positions: [[1.377, 2.857], [0.755, 2.116], [1.284, 1.271], [2.161, 1.933]]
    start_offset: [-0.136, 0.419]
    walkers:
      - {start: [4.113, 7.497], goal: [-2.0, -0.394], via: [[3.645, 0.652], [2.901, -0.394]], aggressive: true, speed: 0.669}
  - name: validation_000124_scurve_crowd
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.528, 0.0], [2.905, 0.016], [3.278, 0.066], [3.646, 0.147], [4.005, 0.261], [4.353, 0.405], [4.687, 0.58], [5.004, 0.782], [5.303, 1.012], [5.58, 1.267], [5.834, 1.545], [6.063, 1.844], [6.571, 2.573], [6.798, 2.876], [7.045, 3.162], [7.312, 3.431], [7.596, 3.681], [7.897, 3.911], [8.213, 4.12], [8.542, 4.306], [8.883, 4.47], [9.235, 4.609], [9.596, 4.725], [9.963, 4.815], [10.336, 4.879], [10.713, 4.918], [11.091, 4.931], [13.05, 4.931]]}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [20000000124]
    crowd_center: [6.609, 1.142]
    crowd_radius: 3.77
  - name: validation_000125_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.29, 0.0], [4.346, 5.839]]}
    static: 0
    regular: 1
    aggressive: 2
    seeds: [20000000125]
    crowd_center: [3.576, 2.479]
    crowd_radius: 4.05
    start_offset: [0.189, -0.074]
  - name: validation_000126_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.981, 0.0], [10.182, -3.635], [13.595, -4.926], [17.23, -1.169]]}
    static: 8
    regular: 0
    aggressive: 0
    seeds: [20000000126]
    static_positions: [[10.56, -3.17], [11.457, -2.627], [3.195, -1.67], [2.896, -0.567], [1.879, -0.91], [2.222, -1.846], [13.824, -2.456], [12.67, -2.805]]
    start_offset: [0.364, -0.267]
  - name: validation_000127_polyline_groups
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.78, 0.0], [5.375, 3.956], [10.413, 0.742]]}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000127]
    static_positions: [[10.072, 2.046], [9.298, 2.873]]
    start_offset: [-0.231, 0.206]
  - name: validation_000128_circle_corridor
    group: circle
    path: {type: circle, diameter: 8.193, clockwise: true}
    static: 9
    regular: 0
    aggressive: 0
    seeds: [20000000128]
    static_positions: [[-0.297, -9.717], [-0.529, -6.588], [-1.942, -9.422], [-3.113, -8.752], [-1.814, -5.832], [-4.466, -7.749], [-5.281, -6.255], [-2.399, -4.629], [-5.657, -4.648]]
    start_offset: [0.425, 0.103]
  - name: validation_000129_straight_along
    group: straight
    path: {type: straight, length: 8.139}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000129]
    start_offset: [0.355, -0.472]
    walkers:
      - {start: [4.664, -0.135], goal: [9.639, -0.135], aggressive: true, speed: 0.53}
      - {start: [5.353, 0.298], goal: [9.639, 0.298], aggressive: false, speed: 0.376}
      - {start: [2.711, -0.288], goal: [9.639, -0.288], aggressive: false, speed: 0.391}
  - name: validation_000130_straight_mixed
    group: straight
    path: {type: straight, length: 8.717}
    static: 3
    regular: 0
    aggressive: 0
    seeds: [20000000130]
    static_positions: [[6.538, -0.913], [5.468, -1.251], [6.36, -2.094]]
  - name: validation_000131_straight_head_on_group
    group: straight
    path: {type: straight, length: 11.041}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000131]
    walkers:
      - {start: [15.841, -0.202], goal: [-2.0, -0.202], aggressive: false, speed: 0.713}
      - {start: [15.726, -1.163], goal: [-2.0, -1.163], aggressive: true, speed: 0.713}
      - {start: [15.758, -2.124], goal: [-2.0, -2.124], aggressive: false, speed: 0.713}
  - name: validation_000132_polyline_mixed
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.777, 0.0], [7.646, 4.993]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000132]
    walkers:
      - {start: [6.425, 1.237], goal: [-2.0, -0.173], via: [[6.104, 0.38], [5.319, -0.173]], aggressive: false, speed: 0.756}
      - {start: [5.736, -0.131], goal: [-2.0, -0.146], aggressive: false, speed: 0.627}
      - {start: [4.246, 0.121], goal: [-2.0, 0.121], aggressive: false, speed: 0.957}
      - {start: [7.199, 0.857], goal: [-2.0, -1.031], via: [[6.881, 0.008], [5.251, -1.031]], aggressive: true, speed: 0.669}
  - name: validation_000133_polyline_standing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.011, 0.0], [5.597, 1.303]]}
    static: 1
    regular: 0
    aggressive: 0
    seeds: [20000000133]
    static_positions: [[2.616, 0.135]]
    start_offset: [-0.124, 0.148]
  - name: validation_000134_straight_groups
    group: straight
    path: {type: straight, length: 10.309}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000134]
    static_positions: [[3.65, -0.505], [3.045, -1.289]]
  - name: validation_000135_circle_mixed
    group: circle
    path: {type: circle, diameter: 8.393, clockwise: true}
    static: 7
    regular: 3
    aggressive: 1
    seeds: [20000000135]
    static_positions: [[2.287, -9.474], [0.917, -6.754], [1.248, -9.723], [0.334, -9.92], [-0.141, -6.884], [-0.724, -9.814], [-1.958, -9.549]]
    crowd_center: [1.877, -7.401]
    crowd_radius: 4.253
    walkers:
      - {start: [3.903, -4.096], goal: [-2.006, -0.243], via: [[3.784, -3.233], [3.471, -2.405], [2.986, -1.68], [2.354, -1.081], [1.604, -0.636], [0.761, -0.366]], aggressive: false, speed: 0.708}
      - {start: [2.951, -4.059], goal: [-2.029, -1.194], via: [[2.852, -3.427], [2.62, -2.832], [2.227, -2.255], [1.757, -1.822], [1.205, -1.5], [0.539, -1.291]], aggressive: false, speed: 0.708}
  - name: validation_000136_polyline_crossing
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [2.74, 0.0], [3.068, -4.584], [-1.431, -4.963], [-5.195, -7.011]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000136]
    start_offset: [0.117, 0.089]
    walkers:
      - {start: [0.572, -8.008], goal: [-4.793, -2.886], aggressive: false, speed: 0.76}
      - {start: [1.546, -8.182], goal: [-4.415, -2.491], aggressive: false, speed: 0.793}
  - name: validation_000137_scurve_crossing
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [1.722, 0.0], [2.097, -0.013], [2.469, -0.052], [2.839, -0.116], [3.203, -0.207], [3.559, -0.322], [3.907, -0.461], [4.245, -0.624], [4.57, -0.81], [4.882, -1.019], [5.179, -1.248], [5.459, -1.497], [5.721, -1.765], [5.964, -2.051], [6.186, -2.353], [6.426, -2.656], [6.706, -2.922], [7.02, -3.148], [7.362, -3.328], [7.725, -3.46], [8.104, -3.539], [8.489, -3.566], [11.153, -3.566]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000137]
    start_offset: [-0.306, 0.448]
    walkers:
      - {start: [10.029, -0.689], goal: [7.166, -6.414], aggressive: false, speed: 0.791}
      - {start: [6.357, -7.06], goal: [9.64, -0.495], aggressive: false, speed: 0.862}
  - name: validation_000138_straight_crossing
    group: straight
    path: {type: straight, length: 14.819}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000138]
    walkers:
      - {start: [8.795, 3.085], goal: [7.039, -3.202], aggressive: false, speed: 0.807}
      - {start: [6.319, -4.08], goal: [8.355, 3.208], aggressive: false, speed: 0.883}
      - {start: [9.309, 5.101], goal: [6.993, -3.189], aggressive: false, speed: 0.851}
      - {start: [6.041, -6.163], goal: [8.636, 3.129], aggressive: false, speed: 0.772}
      - {start: [10.269, 6.993], goal: [7.394, -3.301], aggressive: false, speed: 0.79}
      - {start: [5.418, -8.148], goal: [8.573, 3.147], aggressive: true, speed: 0.793}
      - {start: [10.221, 9.166], goal: [6.786, -3.131], aggressive: false, speed: 0.877}
      - {start: [4.593, -10.078], goal: [8.307, 3.221], aggressive: false, speed: 0.784}
  - name: validation_000139_straight_mixed
    group: straight
    path: {type: straight, length: 12.248}
    static: 4
    regular: 4
    aggressive: 2
    seeds: [20000000139]
    static_positions: [[2.693, -0.953], [4.225, -2.002], [10.769, -0.025], [9.636, -0.291]]
    crowd_center: [7.867, 0.581]
    crowd_radius: 4.448
    start_offset: [0.024, 0.126]
    walkers:
      - {start: [6.449, 0.196], goal: [-2.0, 0.196], aggressive: false, speed: 0.95}
      - {start: [5.556, 0.063], goal: [-2.0, 0.063], aggressive: false, speed: 0.97}
  - name: validation_000140_polyline_head_on_group
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.858, 0.0], [7.794, 2.717], [3.293, 6.436]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000140]
    start_offset: [0.045, 0.386]
    walkers:
      - {start: [5.441, 0.707], goal: [-2.0, 0.123], via: [[4.785, 0.123]], aggressive: false, speed: 0.957}
      - {start: [4.749, 1.339], goal: [-2.0, 1.057], aggressive: false, speed: 0.957}
      - {start: [4.259, 2.158], goal: [-2.0, 1.991], aggressive: false, speed: 0.957}
  - name: validation_000141_polyline_empty
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [4.86, 0.0], [4.604, -5.277], [0.103, -6.522], [-2.412, -8.699]]}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000141]
    start_offset: [-0.443, 0.191]
  - name: validation_000142_scurve_mixed
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.582, 0.0], [2.98, 0.031], [3.368, 0.124], [3.736, 0.276], [4.077, 0.484], [4.38, 0.743], [4.64, 1.045], [4.849, 1.385], [5.003, 1.753], [5.098, 2.14], [5.131, 2.537], [5.101, 2.935], [4.85, 4.571], [4.811, 4.955], [4.811, 5.341], [4.85, 5.724], [4.927, 6.102], [5.043, 6.47], [5.195, 6.824], [5.382, 7.162], [5.602, 7.478], [5.853, 7.771], [6.132, 8.037], [6.437, 8.273], [6.765, 8.477], [7.111, 8.647], [7.472, 8.781], [7.846, 8.877], [8.227, 8.936], [8.612, 8.955], [10.226, 8.955]]}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [20000000142]
    crowd_center: [4.948, 2.732]
    crowd_radius: 3.811
    start_offset: [0.37, 0.107]
    walkers:
      - {start: [1.672, 5.142], goal: [8.427, -2.014], aggressive: false, speed: 0.987}
      - {start: [9.081, -2.642], goal: [1.704, 5.173], aggressive: false, speed: 0.965}
  - name: validation_000143_circle_standing
    group: circle
    path: {type: circle, diameter: 5.332, clockwise: false}
    static: 2
    regular: 0
    aggressive: 0
    seeds: [20000000143]
    static_positions: [[-2.672, 3.54], [-2.488, 5.999]]
    start_offset: [0.057, 0.181]
  - name: validation_000144_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [5.766, 0.0], [9.077, -1.944], [11.561, -5.903]]}
    static: 0
    regular: 4
    aggressive: 1
    seeds: [20000000144]
    crowd_center: [9.482, -1.212]
    crowd_radius: 4.146
  - name: validation_000145_polyline_crowd
    group: polyline
    path: {type: polyline, points: [[0.0, 0.0], [3.495, 0.0], [6.796, -1.49]]}
    static: 0
    regular: 4
    aggressive: 2
    seeds: [20000000145]
    crowd_center: [3.384, -0.927]
    crowd_radius: 4.753
    start_offset: [0.472, 0.459]
  - name: validation_000146_circle_head_on_group
    group: circle
    path: {type: circle, diameter: 4.926, clockwise: false}
    static: 0
    regular: 0
    aggressive: 0
    seeds: [20000000146]
    start_offset: [-0.278, 0.21]
    walkers:
      - {start: [-1.511, 4.861], goal: [-1.983, -0.454], via: [[-0.512, 5.251], [0.53, 5.248], [1.525, 4.852], [2.304, 4.115], [2.745, 3.171], [2.811, 2.101], [2.491, 1.11], [1.81, 0.282], [0.871, -0.235]], aggressive: true, speed: 0.794}
      - {start: [-2.335, 5.398], goal: [-1.946, -1.369], via: [[-1.131, 6.039], [0.328, 6.199], [1.736, 5.787], [2.879, 4.867], [3.548, 3.678], [3.742, 2.224], [3.364, 0.807], [2.472, -0.358], [1.299, -1.055], [-0.045, -1.292]], aggressive: true, speed: 0.794}
  - name: validation_000147_straight_groups
    group: straight
    path: {type: straight, length: 13.026}
    static: 4
    regular: 0
    aggressive: 0
    seeds: [20000000147]
    static_positions: [[4.475, 1.551], [5.557, 1.477], [6.749, 1.65], [7.652, 0.983]]
  - name: validation_000148_circle_crowd
    group: circle
    path: {type: circle, diameter: 6.06, clockwise: true}
    static: 0
    regular: 3
    aggressive: 2
    seeds: [20000000148]
    crowd_center: [-2.104, -5.449]
    crowd_radius: 4.743
  - name: validation_000149_scurve_corridor
    group: scurve
    path: {type: polyline, points: [[0.0, 0.0], [2.727, 0.0], [3.115, 0.028], [3.495, 0.113], [3.859, 0.251], [4.198, 0.441], [4.506, 0.679], [4.777, 0.958], [5.004, 1.274], [5.183, 1.62], [5.31, 1.987], [5.382, 2.37], [5.398, 2.759], [5.414, 3.156], [5.488, 3.546], [5.617, 3.922], [5.8, 4.275], [6.032, 4.597], [6.308, 4.883], [6.623, 5.125], [6.97, 5.319], [7.341, 5.461], [7.729, 5.547], [8.126, 5.576], [9.178, 5.576]]}
    static: 12
    regular: 0
    aggressive: 0
    seeds: [20000000149]
    static_positions: [[1.231, 1.499], [1.827, -1.5], [2.511, 1.459], [3.303, -1.43], [5.234, -0.602], [3.613, 1.882], [6.413, 0.846], [6.949, 2.677], [4.02, 3.784], [4.887, 5.326], [7.34, 3.902], [6.583, 6.834]]
    start_offset: [0.148, -0.437]
