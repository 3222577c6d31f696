"""The rclpy nodes: thin wrappers over the core (parameters in, core calls, messages out)."""
