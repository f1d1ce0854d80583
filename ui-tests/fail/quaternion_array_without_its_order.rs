// glam, SciPy and ROS write quaternions scalar last, [x, y, z, w]. The
// constructor of four numbers says its order: there is no unnamed form for
// a scalar-last array to pass through as scalar-first.
use hassenpflug::EulerParameters;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let from_ros = [0.0, 0.0, 0.38268343236508984, 0.9238795325112867];
    let _q = EulerParameters::<S, R>::try_from_array(from_ros);
}
