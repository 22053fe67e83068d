//! Property tests: identities that hold for any state, symmetry, phase lock.
