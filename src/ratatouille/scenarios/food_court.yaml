# A food-court scene of 15 people on a bent taught path: 5 people standing (at tables / in line),
# 7 regular walkers and 3 aggressive ones (on phones) crossing a 6 m circle. No code needed:
#   ratatouille eval --driver expert --scenarios src/ratatouille/scenarios/food_court.yaml
name: food_court
sim: {crowd_noise: 0.8}
scenarios:
  - name: food_court_15
    group: food_court
    path: {type: polyline, points: [[0, 0], [4, 0], [7, 2], [10, 2]]}
    static: 5
    static_positions: [[2.0, 0.05], [3.2, -0.1], [5.5, 1.0], [8.0, 2.05], [9.0, 1.9]]
    regular: 7
    aggressive: 3
    crowd_center: [5.0, 1.0]
    crowd_radius: 6.0
    seeds: [11, 12, 13, 14]
