"""Geometry core: SE(3) poses, oriented boxes and their BEV overlap, SUMO's position convention."""

from .boxes import BOX_DIM, bev_corners, box_corners, box_poses, points_in_boxes, transform_boxes, wrap_angle
from .overlap import BEV_DIM, bev_box_corners, bev_boxes, bev_boxes_overlap, bev_pairs_overlap
from .poses import (
    compose,
    interpolate,
    interpolate_in_time,
    invert,
    make_pose,
    pose_from_xyz_yaw,
    rotation_exp,
    rotation_log,
    rotation_z,
    transform_points,
    transform_vectors,
    yaw_of,
)
from .sumo import center_to_sumo, heading_from_sumo_angle, sumo_angle_from_heading, sumo_to_center

__all__ = [
    "BEV_DIM",
    "BOX_DIM",
    "bev_box_corners",
    "bev_boxes",
    "bev_boxes_overlap",
    "bev_corners",
    "bev_pairs_overlap",
    "box_corners",
    "box_poses",
    "center_to_sumo",
    "compose",
    "heading_from_sumo_angle",
    "interpolate",
    "interpolate_in_time",
    "invert",
    "make_pose",
    "points_in_boxes",
    "pose_from_xyz_yaw",
    "rotation_exp",
    "rotation_log",
    "rotation_z",
    "sumo_angle_from_heading",
    "sumo_to_center",
    "transform_boxes",
    "transform_points",
    "transform_vectors",
    "wrap_angle",
    "yaw_of",
]
