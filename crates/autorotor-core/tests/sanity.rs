//! Physics sanity against the paper's numbers.
