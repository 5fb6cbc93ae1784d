#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Robot<const N: usize>;

// A generic tuple struct is wrong twice: both problems are reported at once.
#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Wrapped<T>(std::marker::PhantomData<T>);

fn main() {}
