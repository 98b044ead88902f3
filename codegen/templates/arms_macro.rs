/// Calls `$m!(module, TypeName, N)` once per arm, so hand-written code can implement traits
/// for every arm without listing them (see the `hinfgen` crate's `Arm` trait).
#[macro_export]
macro_rules! for_each_arm {
    ($m:ident) => {
{% for a in arms %}        $m!({{ a.module }}, {{ a.type_name }}, {{ a.n }});
{% endfor %}    };
}
