/* ---- {{ a.summary }} ---- */

/** Number of joints of arm {{ a.module }}. */
#define HINFGEN_{{ a.upper }}_N {{ a.n }}
{% for s in a.statics %}
/** {{ s.doc }} */
{{ s.c_decl }}
{% endfor %}
{% for f in a.functions %}
/**
 * {{ f.summary }}
{% for arg in f.args %} * @param {{ arg.name }} {{ arg.doc }}
{% endfor %} * @return HINFGEN_OK, or HINFGEN_ERR_NULL / HINFGEN_ERR_ALIGN for a bad pointer.
 */
int32_t {{ f.symbol }}({% for arg in f.args %}{{ arg.c_param }}{% if !loop.last %}, {% endif %}{% endfor %});
{% endfor %}
/**
 * The controller of arm {{ a.module }}: the design its laws take, the effort limits and the law.
 * hinfgen_{{ a.module }}_controller_init fills it with the arm file's design, the arm's effort
 * limits and {{ a.default_law_c }}; any field may be changed afterwards.
 */
typedef struct hinfgen_{{ a.module }}_controller {
{% for fld in a.fields %}    /** {{ fld.doc }} */
    {{ fld.c_decl }}
{% endfor %}    /** HINFGEN_LAW_*: the law hinfgen_{{ a.module }}_controller_update runs */
    int32_t law;
} hinfgen_{{ a.module }}_controller;

/** Fills *ctrl with the defaults. @return HINFGEN_OK or HINFGEN_ERR_NULL / HINFGEN_ERR_ALIGN. */
int32_t hinfgen_{{ a.module }}_controller_init(hinfgen_{{ a.module }}_controller *ctrl);

/** sizeof(hinfgen_{{ a.module }}_controller) as the library was compiled. */
size_t hinfgen_{{ a.module }}_controller_size(void);

/**
 * One control update: ctrl->law at the state (q [rad], qd [rad/s]) and the reference
 * (q_ref [rad], qd_ref [rad/s], qdd_ref [rad/s^2]), each joint's torque saturated at
 * +-ctrl->effort, into tau [N m]; every array has {{ a.n }} values.
 * @return HINFGEN_OK; HINFGEN_ERR_LAW, HINFGEN_ERR_EFFORT, HINFGEN_ERR_NULL or HINFGEN_ERR_ALIGN
 *         (then tau is unchanged).
 */
int32_t hinfgen_{{ a.module }}_controller_update(const hinfgen_{{ a.module }}_controller *ctrl,
    const double q[{{ a.n }}], const double qd[{{ a.n }}], const double q_ref[{{ a.n }}],
    const double qd_ref[{{ a.n }}], const double qdd_ref[{{ a.n }}], double tau[{{ a.n }}]);
