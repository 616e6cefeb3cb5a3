"""Whole-body control: contacts and the momentum-based QP controller."""
