/// Calls `$m!(module, TypeName, N)` once per arm compiled in, so hand-written code can be
/// generic over the arms without listing them.
#[macro_export]
macro_rules! for_each_arm {
    ($m:ident) => {
{% for a in arms %}        $crate::__arm_{{ a.module }}!($m);
{% endfor %}    };
}

/// [`for_each_arm`] for the planar arms only (whose parameters are `PlanarParams`).
#[macro_export]
macro_rules! for_each_planar_arm {
    ($m:ident) => {
{% for a in arms %}{% if a.model == "planar" %}        $crate::__arm_{{ a.module }}!($m);
{% endif %}{% endfor %}    };
}

{% for a in arms %}
#[cfg(feature = "{{ a.module }}")]
#[doc(hidden)]
#[macro_export]
macro_rules! __arm_{{ a.module }} {
    ($m:ident) => {
        $m!({{ a.module }}, {{ a.type_name }}, {{ a.n }});
    };
}

#[cfg(not(feature = "{{ a.module }}"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __arm_{{ a.module }} {
    ($m:ident) => {};
}
{% endfor -%}
