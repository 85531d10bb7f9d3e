//! Contour tracing: from an occupancy grid back to polygon obstacles (holes included).
