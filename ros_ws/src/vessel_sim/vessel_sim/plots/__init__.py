"""Plots of recorded runs, per vessel (plain Python, no ROS)."""
