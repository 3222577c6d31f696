"""Bags of every kind: writing (ROS 1 .bag, ROS 2 mcap / sqlite3) and reading for replay."""
