"""Recorded datasets' own files, apart from bags: Newer College pose files and KITTI raw drives."""
