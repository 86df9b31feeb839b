# detector: YOLOX person detection on the Ouster reflectivity/range images (ratatouille_nodes/detector.py).
/**:
  ros__parameters:
    checkpoint: models/yolox_nano_person.pth   # ours, or an official yolox_*.pth (then set model_name)
    model_name: ""              # official checkpoints only: nano, tiny, s, m, l, x (COCO, person = class 0)
    channels: ""                # "" = the checkpoint's own (official: gray = reflectivity x 3)
    score_threshold: 0.4        # objectness x person score
    nms_iou: 0.45               # OpenCV NMS overlap
    torch_threads: 1            # the node shares the CPU with the stack
    reflec_topic: /ouster/reflec_image
    range_topic: /ouster/range_image
    metadata_topic: /ouster/metadata
    detections_topic: /ratatouille/detections
    frame_id: ""                # "" = the images' frame (os_sensor)
    pair_tolerance: 0.001       # s: reflectivity and range images of one scan share a stamp
    pair_window: 0.3            # s: an image whose partner has not come this far behind the newest is dropped
    error_period: 2.0           # s: bad-input errors are logged at most this often (per kind)
