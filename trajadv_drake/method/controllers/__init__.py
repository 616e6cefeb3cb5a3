"""The controllers that turn the reference into torques, and the choice among them."""
