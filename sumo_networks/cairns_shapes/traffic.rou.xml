<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 13:48:58.349103 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="network/scenario.net.xml"/>
    <output-trip-file value="network/traffic.rou.trips.xml"/>
    <route-file value="network/traffic.rou.xml"/>
    <prefix value="car"/>
    <vehicle-class value="passenger"/>
    <fringe-factor value="5"/>
    <seed value="0"/>
    <min-distance value="300.0"/>
    <remove-loops value="True"/>
    <begin value="19440.0"/>
    <end value="88560.0"/>
    <period value="18.0"/>
</configuration>
-->

<!-- generated on 2026-12-17T13:48:58.068950+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="network/scenario.net.xml"/>
        <route-files value="network/traffic.rou.trips.xml"/>
    </input>

    <output>
        <output-file value="network/traffic.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <processing>
        <remove-loops value="true"/>
    </processing>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car_passenger" vClass="passenger"/>
    <vehicle id="car0" type="car_passenger" depart="19440.00">
        <route edges="e356 e181 e159 e331 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car1" type="car_passenger" depart="19458.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2" type="car_passenger" depart="19476.00">
        <route edges="e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e336 e169"/>
    </vehicle>
    <vehicle id="car3" type="car_passenger" depart="19494.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321 e120"/>
    </vehicle>
    <vehicle id="car4" type="car_passenger" depart="19512.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car5" type="car_passenger" depart="19530.00">
        <route edges="e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car6" type="car_passenger" depart="19548.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car7" type="car_passenger" depart="19566.00">
        <route edges="e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car8" type="car_passenger" depart="19584.00">
        <route edges="e340 -e67 e65 e42 e43 e45 e60"/>
    </vehicle>
    <vehicle id="car9" type="car_passenger" depart="19602.00">
        <route edges="e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car10" type="car_passenger" depart="19620.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car11" type="car_passenger" depart="19638.00">
        <route edges="e188 e190 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car12" type="car_passenger" depart="19656.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car13" type="car_passenger" depart="19674.00">
        <route edges="e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car14" type="car_passenger" depart="19692.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car15" type="car_passenger" depart="19710.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353"/>
    </vehicle>
    <vehicle id="car16" type="car_passenger" depart="19728.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car17" type="car_passenger" depart="19746.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335"/>
    </vehicle>
    <vehicle id="car18" type="car_passenger" depart="19764.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175 e29"/>
    </vehicle>
    <vehicle id="car19" type="car_passenger" depart="19782.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car20" type="car_passenger" depart="19800.00">
        <route edges="e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182 e183 -e67"/>
    </vehicle>
    <vehicle id="car21" type="car_passenger" depart="19818.00">
        <route edges="e123 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car22" type="car_passenger" depart="19836.00">
        <route edges="-e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car23" type="car_passenger" depart="19854.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car24" type="car_passenger" depart="19872.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e186"/>
    </vehicle>
    <vehicle id="car25" type="car_passenger" depart="19890.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car26" type="car_passenger" depart="19908.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car27" type="car_passenger" depart="19926.00">
        <route edges="e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car28" type="car_passenger" depart="19944.00">
        <route edges="-e291 e292 -e288 -e287 -e285 -e231 e230 e232"/>
    </vehicle>
    <vehicle id="car29" type="car_passenger" depart="19962.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car30" type="car_passenger" depart="19980.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car31" type="car_passenger" depart="19998.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car32" type="car_passenger" depart="20016.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car33" type="car_passenger" depart="20034.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car34" type="car_passenger" depart="20052.00">
        <route edges="e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car35" type="car_passenger" depart="20070.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222 e284"/>
    </vehicle>
    <vehicle id="car36" type="car_passenger" depart="20088.00">
        <route edges="-e190 -e188 e189 e325 e213 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car37" type="car_passenger" depart="20106.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car38" type="car_passenger" depart="20124.00">
        <route edges="e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car39" type="car_passenger" depart="20142.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car40" type="car_passenger" depart="20160.00">
        <route edges="e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car41" type="car_passenger" depart="20178.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car42" type="car_passenger" depart="20196.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car43" type="car_passenger" depart="20214.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car44" type="car_passenger" depart="20232.00">
        <route edges="e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car45" type="car_passenger" depart="20250.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car46" type="car_passenger" depart="20268.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car47" type="car_passenger" depart="20286.00">
        <route edges="-e333 -e219 e220 e256 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car48" type="car_passenger" depart="20304.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car49" type="car_passenger" depart="20322.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car50" type="car_passenger" depart="20340.00">
        <route edges="-e238 e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car51" type="car_passenger" depart="20358.00">
        <route edges="-e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car52" type="car_passenger" depart="20376.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car53" type="car_passenger" depart="20394.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e252 e296"/>
    </vehicle>
    <vehicle id="car54" type="car_passenger" depart="20412.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car55" type="car_passenger" depart="20430.00">
        <route edges="e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car56" type="car_passenger" depart="20448.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car57" type="car_passenger" depart="20466.00">
        <route edges="e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car58" type="car_passenger" depart="20484.00">
        <route edges="-e153 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car59" type="car_passenger" depart="20502.00">
        <route edges="e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car60" type="car_passenger" depart="20520.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car61" type="car_passenger" depart="20538.00">
        <route edges="e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77"/>
    </vehicle>
    <vehicle id="car62" type="car_passenger" depart="20556.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 -e178 e179"/>
    </vehicle>
    <vehicle id="car63" type="car_passenger" depart="20574.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car64" type="car_passenger" depart="20592.00">
        <route edges="e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28"/>
    </vehicle>
    <vehicle id="car65" type="car_passenger" depart="20610.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car66" type="car_passenger" depart="20628.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e137"/>
    </vehicle>
    <vehicle id="car67" type="car_passenger" depart="20646.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car68" type="car_passenger" depart="20664.00">
        <route edges="-e306 e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car69" type="car_passenger" depart="20682.00">
        <route edges="e304 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58"/>
    </vehicle>
    <vehicle id="car70" type="car_passenger" depart="20700.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car71" type="car_passenger" depart="20718.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car72" type="car_passenger" depart="20736.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car73" type="car_passenger" depart="20754.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car74" type="car_passenger" depart="20772.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364"/>
    </vehicle>
    <vehicle id="car75" type="car_passenger" depart="20790.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car76" type="car_passenger" depart="20808.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car77" type="car_passenger" depart="20826.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car78" type="car_passenger" depart="20844.00">
        <route edges="e117 e39 e118 e41 e42 e43 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car79" type="car_passenger" depart="20862.00">
        <route edges="e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car80" type="car_passenger" depart="20880.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car81" type="car_passenger" depart="20898.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car82" type="car_passenger" depart="20916.00">
        <route edges="-e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11"/>
    </vehicle>
    <vehicle id="car83" type="car_passenger" depart="20934.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car84" type="car_passenger" depart="20952.00">
        <route edges="e131 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car85" type="car_passenger" depart="20970.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car86" type="car_passenger" depart="20988.00">
        <route edges="e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car87" type="car_passenger" depart="21006.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e160"/>
    </vehicle>
    <vehicle id="car88" type="car_passenger" depart="21024.00">
        <route edges="e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car89" type="car_passenger" depart="21042.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car90" type="car_passenger" depart="21060.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car91" type="car_passenger" depart="21078.00">
        <route edges="e26 e124 e27 e175 e30 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car92" type="car_passenger" depart="21096.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car93" type="car_passenger" depart="21114.00">
        <route edges="e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car94" type="car_passenger" depart="21132.00">
        <route edges="e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car95" type="car_passenger" depart="21150.00">
        <route edges="e175 e30 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car96" type="car_passenger" depart="21168.00">
        <route edges="-e282 e283 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car97" type="car_passenger" depart="21186.00">
        <route edges="-e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car98" type="car_passenger" depart="21204.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car99" type="car_passenger" depart="21222.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car100" type="car_passenger" depart="21240.00">
        <route edges="e186 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car101" type="car_passenger" depart="21258.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car102" type="car_passenger" depart="21276.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e99"/>
    </vehicle>
    <vehicle id="car103" type="car_passenger" depart="21294.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car104" type="car_passenger" depart="21312.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car105" type="car_passenger" depart="21330.00">
        <route edges="e156 -e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car106" type="car_passenger" depart="21348.00">
        <route edges="e119 e71 e115 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car107" type="car_passenger" depart="21366.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car108" type="car_passenger" depart="21384.00">
        <route edges="e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car109" type="car_passenger" depart="21402.00">
        <route edges="-e222 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car110" type="car_passenger" depart="21420.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car111" type="car_passenger" depart="21438.00">
        <route edges="-e102 -e101 -e97 -e95 e96 e93 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car112" type="car_passenger" depart="21456.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car113" type="car_passenger" depart="21474.00">
        <route edges="-e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car114" type="car_passenger" depart="21492.00">
        <route edges="e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188"/>
    </vehicle>
    <vehicle id="car115" type="car_passenger" depart="21510.00">
        <route edges="e332 e187 e356 e180 e182 e183 -e67 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car116" type="car_passenger" depart="21528.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22"/>
    </vehicle>
    <vehicle id="car117" type="car_passenger" depart="21546.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car118" type="car_passenger" depart="21564.00">
        <route edges="e38 e108 e109"/>
    </vehicle>
    <vehicle id="car119" type="car_passenger" depart="21582.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e238"/>
    </vehicle>
    <vehicle id="car120" type="car_passenger" depart="21600.00">
        <route edges="e72 e74 e75 e77 e78"/>
    </vehicle>
    <vehicle id="car121" type="car_passenger" depart="21618.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car122" type="car_passenger" depart="21636.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car123" type="car_passenger" depart="21654.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car124" type="car_passenger" depart="21672.00">
        <route edges="e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car125" type="car_passenger" depart="21690.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car126" type="car_passenger" depart="21708.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247 -e249"/>
    </vehicle>
    <vehicle id="car127" type="car_passenger" depart="21726.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car128" type="car_passenger" depart="21744.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car129" type="car_passenger" depart="21762.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car130" type="car_passenger" depart="21780.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car131" type="car_passenger" depart="21798.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car132" type="car_passenger" depart="21816.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115"/>
    </vehicle>
    <vehicle id="car133" type="car_passenger" depart="21834.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car134" type="car_passenger" depart="21852.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car135" type="car_passenger" depart="21870.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e67 -e183 e184 -e180"/>
    </vehicle>
    <vehicle id="car136" type="car_passenger" depart="21888.00">
        <route edges="e156 -e153 e154 -e137 -e135 e134 -e132 e133"/>
    </vehicle>
    <vehicle id="car137" type="car_passenger" depart="21906.00">
        <route edges="e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car138" type="car_passenger" depart="21924.00">
        <route edges="e55 e210 e216 e353 e345 e202 -e200 e201 -e197 e198"/>
    </vehicle>
    <vehicle id="car139" type="car_passenger" depart="21942.00">
        <route edges="e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car140" type="car_passenger" depart="21960.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car141" type="car_passenger" depart="21978.00">
        <route edges="e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car142" type="car_passenger" depart="21996.00">
        <route edges="e112 -e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car143" type="car_passenger" depart="22014.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69"/>
    </vehicle>
    <vehicle id="car144" type="car_passenger" depart="22032.00">
        <route edges="e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car145" type="car_passenger" depart="22050.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car146" type="car_passenger" depart="22068.00">
        <route edges="e188 e190 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car147" type="car_passenger" depart="22086.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car148" type="car_passenger" depart="22104.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car149" type="car_passenger" depart="22122.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332 e186"/>
    </vehicle>
    <vehicle id="car150" type="car_passenger" depart="22140.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car151" type="car_passenger" depart="22158.00">
        <route edges="e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 -e178"/>
    </vehicle>
    <vehicle id="car152" type="car_passenger" depart="22176.00">
        <route edges="e14 e20 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car153" type="car_passenger" depart="22194.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car154" type="car_passenger" depart="22212.00">
        <route edges="e169 e176 -e64 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car155" type="car_passenger" depart="22230.00">
        <route edges="e183 -e67 e65 e42"/>
    </vehicle>
    <vehicle id="car156" type="car_passenger" depart="22248.00">
        <route edges="e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60"/>
    </vehicle>
    <vehicle id="car157" type="car_passenger" depart="22266.00">
        <route edges="e178 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car158" type="car_passenger" depart="22284.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166"/>
    </vehicle>
    <vehicle id="car159" type="car_passenger" depart="22302.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138"/>
    </vehicle>
    <vehicle id="car160" type="car_passenger" depart="22320.00">
        <route edges="e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car161" type="car_passenger" depart="22338.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car162" type="car_passenger" depart="22356.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e232"/>
    </vehicle>
    <vehicle id="car163" type="car_passenger" depart="22374.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car164" type="car_passenger" depart="22392.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car165" type="car_passenger" depart="22410.00">
        <route edges="e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car166" type="car_passenger" depart="22428.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car167" type="car_passenger" depart="22446.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car168" type="car_passenger" depart="22464.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car169" type="car_passenger" depart="22482.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car170" type="car_passenger" depart="22500.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car171" type="car_passenger" depart="22518.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car172" type="car_passenger" depart="22536.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car173" type="car_passenger" depart="22554.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car174" type="car_passenger" depart="22572.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336"/>
    </vehicle>
    <vehicle id="car175" type="car_passenger" depart="22590.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car176" type="car_passenger" depart="22608.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e347"/>
    </vehicle>
    <vehicle id="car177" type="car_passenger" depart="22626.00">
        <route edges="e188 e190 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car178" type="car_passenger" depart="22644.00">
        <route edges="e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car179" type="car_passenger" depart="22662.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138"/>
    </vehicle>
    <vehicle id="car180" type="car_passenger" depart="22680.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car181" type="car_passenger" depart="22698.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car182" type="car_passenger" depart="22716.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e281"/>
    </vehicle>
    <vehicle id="car183" type="car_passenger" depart="22734.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car184" type="car_passenger" depart="22752.00">
        <route edges="e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car185" type="car_passenger" depart="22770.00">
        <route edges="-e230 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car186" type="car_passenger" depart="22788.00">
        <route edges="e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car187" type="car_passenger" depart="22806.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 e318"/>
    </vehicle>
    <vehicle id="car188" type="car_passenger" depart="22824.00">
        <route edges="-e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car189" type="car_passenger" depart="22842.00">
        <route edges="e212 e214 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car190" type="car_passenger" depart="22860.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car191" type="car_passenger" depart="22878.00">
        <route edges="e331 e335 e341"/>
    </vehicle>
    <vehicle id="car192" type="car_passenger" depart="22896.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car193" type="car_passenger" depart="22914.00">
        <route edges="e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car194" type="car_passenger" depart="22932.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car195" type="car_passenger" depart="22950.00">
        <route edges="e203 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car196" type="car_passenger" depart="22968.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car197" type="car_passenger" depart="22986.00">
        <route edges="e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car198" type="car_passenger" depart="23004.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car199" type="car_passenger" depart="23022.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car200" type="car_passenger" depart="23040.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car201" type="car_passenger" depart="23058.00">
        <route edges="e35 e125 e72 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car202" type="car_passenger" depart="23076.00">
        <route edges="-e153 -e151 e152 e157 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car203" type="car_passenger" depart="23094.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car204" type="car_passenger" depart="23112.00">
        <route edges="-e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car205" type="car_passenger" depart="23130.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car206" type="car_passenger" depart="23148.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car207" type="car_passenger" depart="23166.00">
        <route edges="e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car208" type="car_passenger" depart="23184.00">
        <route edges="e188 e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247 -e249"/>
    </vehicle>
    <vehicle id="car209" type="car_passenger" depart="23202.00">
        <route edges="-e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car210" type="car_passenger" depart="23220.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car211" type="car_passenger" depart="23238.00">
        <route edges="-e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car212" type="car_passenger" depart="23256.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car213" type="car_passenger" depart="23274.00">
        <route edges="e197 e199 e200 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car214" type="car_passenger" depart="23292.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car215" type="car_passenger" depart="23310.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car216" type="car_passenger" depart="23328.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car217" type="car_passenger" depart="23346.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car218" type="car_passenger" depart="23364.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65"/>
    </vehicle>
    <vehicle id="car219" type="car_passenger" depart="23382.00">
        <route edges="e336 e169 e176 -e64 e63 e67"/>
    </vehicle>
    <vehicle id="car220" type="car_passenger" depart="23400.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car221" type="car_passenger" depart="23418.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car222" type="car_passenger" depart="23436.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car223" type="car_passenger" depart="23454.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car224" type="car_passenger" depart="23472.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189"/>
    </vehicle>
    <vehicle id="car225" type="car_passenger" depart="23490.00">
        <route edges="e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 -e189"/>
    </vehicle>
    <vehicle id="car226" type="car_passenger" depart="23508.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e75"/>
    </vehicle>
    <vehicle id="car227" type="car_passenger" depart="23526.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car228" type="car_passenger" depart="23544.00">
        <route edges="e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car229" type="car_passenger" depart="23562.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car230" type="car_passenger" depart="23580.00">
        <route edges="-e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car231" type="car_passenger" depart="23598.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car232" type="car_passenger" depart="23616.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car233" type="car_passenger" depart="23634.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car234" type="car_passenger" depart="23652.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car235" type="car_passenger" depart="23670.00">
        <route edges="-e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car236" type="car_passenger" depart="23688.00">
        <route edges="e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car237" type="car_passenger" depart="23706.00">
        <route edges="-e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car238" type="car_passenger" depart="23724.00">
        <route edges="-e150 e149 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car239" type="car_passenger" depart="23742.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car240" type="car_passenger" depart="23760.00">
        <route edges="e6 e328 e7 e9 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car241" type="car_passenger" depart="23778.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car242" type="car_passenger" depart="23796.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142"/>
    </vehicle>
    <vehicle id="car243" type="car_passenger" depart="23814.00">
        <route edges="-e130 e131 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car244" type="car_passenger" depart="23832.00">
        <route edges="e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car245" type="car_passenger" depart="23850.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car246" type="car_passenger" depart="23868.00">
        <route edges="-e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car247" type="car_passenger" depart="23886.00">
        <route edges="e69 e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car248" type="car_passenger" depart="23904.00">
        <route edges="-e109 e110 -e38 e37 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car249" type="car_passenger" depart="23922.00">
        <route edges="-e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e366 e26"/>
    </vehicle>
    <vehicle id="car250" type="car_passenger" depart="23940.00">
        <route edges="e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car251" type="car_passenger" depart="23958.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car252" type="car_passenger" depart="23976.00">
        <route edges="e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car253" type="car_passenger" depart="23994.00">
        <route edges="e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car254" type="car_passenger" depart="24012.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115"/>
    </vehicle>
    <vehicle id="car255" type="car_passenger" depart="24030.00">
        <route edges="e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car256" type="car_passenger" depart="24048.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car257" type="car_passenger" depart="24066.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car258" type="car_passenger" depart="24084.00">
        <route edges="e234 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car259" type="car_passenger" depart="24102.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car260" type="car_passenger" depart="24120.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car261" type="car_passenger" depart="24138.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car262" type="car_passenger" depart="24156.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car263" type="car_passenger" depart="24174.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car264" type="car_passenger" depart="24192.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 -e190"/>
    </vehicle>
    <vehicle id="car265" type="car_passenger" depart="24210.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car266" type="car_passenger" depart="24228.00">
        <route edges="e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car267" type="car_passenger" depart="24246.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car268" type="car_passenger" depart="24264.00">
        <route edges="e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car269" type="car_passenger" depart="24282.00">
        <route edges="e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car270" type="car_passenger" depart="24300.00">
        <route edges="e74 e76 -e152 e151 e154"/>
    </vehicle>
    <vehicle id="car271" type="car_passenger" depart="24318.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car272" type="car_passenger" depart="24336.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car273" type="car_passenger" depart="24354.00">
        <route edges="-e317 -e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115"/>
    </vehicle>
    <vehicle id="car274" type="car_passenger" depart="24372.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car275" type="car_passenger" depart="24390.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car276" type="car_passenger" depart="24408.00">
        <route edges="e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car277" type="car_passenger" depart="24426.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car278" type="car_passenger" depart="24444.00">
        <route edges="-e153 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car279" type="car_passenger" depart="24462.00">
        <route edges="e169 e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car280" type="car_passenger" depart="24480.00">
        <route edges="e179 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77"/>
    </vehicle>
    <vehicle id="car281" type="car_passenger" depart="24498.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e192"/>
    </vehicle>
    <vehicle id="car282" type="car_passenger" depart="24516.00">
        <route edges="e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car283" type="car_passenger" depart="24534.00">
        <route edges="-e317 -e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car284" type="car_passenger" depart="24552.00">
        <route edges="e289 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car285" type="car_passenger" depart="24570.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car286" type="car_passenger" depart="24588.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car287" type="car_passenger" depart="24606.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197"/>
    </vehicle>
    <vehicle id="car288" type="car_passenger" depart="24624.00">
        <route edges="-e279 e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car289" type="car_passenger" depart="24642.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e325"/>
    </vehicle>
    <vehicle id="car290" type="car_passenger" depart="24660.00">
        <route edges="-e102 -e101 -e97 -e95 e96 e93 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car291" type="car_passenger" depart="24678.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car292" type="car_passenger" depart="24696.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 -e21 e22 e98"/>
    </vehicle>
    <vehicle id="car293" type="car_passenger" depart="24714.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car294" type="car_passenger" depart="24732.00">
        <route edges="-e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car295" type="car_passenger" depart="24750.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car296" type="car_passenger" depart="24768.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63"/>
    </vehicle>
    <vehicle id="car297" type="car_passenger" depart="24786.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car298" type="car_passenger" depart="24804.00">
        <route edges="e332 e187 e356 e180 e182 e183 -e67 e66 e69 e71 e115 e321 e121"/>
    </vehicle>
    <vehicle id="car299" type="car_passenger" depart="24822.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car300" type="car_passenger" depart="24840.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e69"/>
    </vehicle>
    <vehicle id="car301" type="car_passenger" depart="24858.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car302" type="car_passenger" depart="24876.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 -e21 e22"/>
    </vehicle>
    <vehicle id="car303" type="car_passenger" depart="24894.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car304" type="car_passenger" depart="24912.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171"/>
    </vehicle>
    <vehicle id="car305" type="car_passenger" depart="24930.00">
        <route edges="e259 -e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car306" type="car_passenger" depart="24948.00">
        <route edges="e326 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car307" type="car_passenger" depart="24966.00">
        <route edges="e110 -e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car308" type="car_passenger" depart="24984.00">
        <route edges="e256 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car309" type="car_passenger" depart="25002.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car310" type="car_passenger" depart="25020.00">
        <route edges="e239 e234 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car311" type="car_passenger" depart="25038.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145"/>
    </vehicle>
    <vehicle id="car312" type="car_passenger" depart="25056.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car313" type="car_passenger" depart="25074.00">
        <route edges="e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car314" type="car_passenger" depart="25092.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car315" type="car_passenger" depart="25110.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119"/>
    </vehicle>
    <vehicle id="car316" type="car_passenger" depart="25128.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car317" type="car_passenger" depart="25146.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car318" type="car_passenger" depart="25164.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car319" type="car_passenger" depart="25182.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car320" type="car_passenger" depart="25200.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44"/>
    </vehicle>
    <vehicle id="car321" type="car_passenger" depart="25218.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car322" type="car_passenger" depart="25236.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car323" type="car_passenger" depart="25254.00">
        <route edges="e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car324" type="car_passenger" depart="25272.00">
        <route edges="e289 -e221 e222"/>
    </vehicle>
    <vehicle id="car325" type="car_passenger" depart="25290.00">
        <route edges="-e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car326" type="car_passenger" depart="25308.00">
        <route edges="e106 -e104 -e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car327" type="car_passenger" depart="25326.00">
        <route edges="e183 -e67 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car328" type="car_passenger" depart="25344.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car329" type="car_passenger" depart="25362.00">
        <route edges="e5 e7 e8 e10 e11 e13 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car330" type="car_passenger" depart="25380.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car331" type="car_passenger" depart="25398.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car332" type="car_passenger" depart="25416.00">
        <route edges="e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341"/>
    </vehicle>
    <vehicle id="car333" type="car_passenger" depart="25434.00">
        <route edges="e340 -e183 e184 -e180 e181 e159 e331 e335 e341"/>
    </vehicle>
    <vehicle id="car334" type="car_passenger" depart="25452.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car335" type="car_passenger" depart="25470.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car336" type="car_passenger" depart="25488.00">
        <route edges="-e178 e179 e341"/>
    </vehicle>
    <vehicle id="car337" type="car_passenger" depart="25506.00">
        <route edges="-e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car338" type="car_passenger" depart="25524.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car339" type="car_passenger" depart="25542.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e281"/>
    </vehicle>
    <vehicle id="car340" type="car_passenger" depart="25560.00">
        <route edges="e248 -e247 -e244 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car341" type="car_passenger" depart="25578.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354"/>
    </vehicle>
    <vehicle id="car342" type="car_passenger" depart="25596.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49"/>
    </vehicle>
    <vehicle id="car343" type="car_passenger" depart="25614.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car344" type="car_passenger" depart="25632.00">
        <route edges="e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car345" type="car_passenger" depart="25650.00">
        <route edges="e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car346" type="car_passenger" depart="25668.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car347" type="car_passenger" depart="25686.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 -e304 e306 -e333"/>
    </vehicle>
    <vehicle id="car348" type="car_passenger" depart="25704.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car349" type="car_passenger" depart="25722.00">
        <route edges="-e284 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car350" type="car_passenger" depart="25740.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242"/>
    </vehicle>
    <vehicle id="car351" type="car_passenger" depart="25758.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car352" type="car_passenger" depart="25776.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car353" type="car_passenger" depart="25794.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car354" type="car_passenger" depart="25812.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car355" type="car_passenger" depart="25830.00">
        <route edges="e43 e45 e60 e63 e67 e339"/>
    </vehicle>
    <vehicle id="car356" type="car_passenger" depart="25848.00">
        <route edges="e122 e367"/>
    </vehicle>
    <vehicle id="car357" type="car_passenger" depart="25866.00">
        <route edges="e123 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car358" type="car_passenger" depart="25884.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151"/>
    </vehicle>
    <vehicle id="car359" type="car_passenger" depart="25902.00">
        <route edges="e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car360" type="car_passenger" depart="25920.00">
        <route edges="e298 e301 -e303"/>
    </vehicle>
    <vehicle id="car361" type="car_passenger" depart="25938.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e313"/>
    </vehicle>
    <vehicle id="car362" type="car_passenger" depart="25956.00">
        <route edges="e117 e40"/>
    </vehicle>
    <vehicle id="car363" type="car_passenger" depart="25974.00">
        <route edges="-e93 e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car364" type="car_passenger" depart="25992.00">
        <route edges="e296 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144"/>
    </vehicle>
    <vehicle id="car365" type="car_passenger" depart="26010.00">
        <route edges="e67 -e183"/>
    </vehicle>
    <vehicle id="car366" type="car_passenger" depart="26028.00">
        <route edges="e183 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car367" type="car_passenger" depart="26046.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car368" type="car_passenger" depart="26064.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363 e191"/>
    </vehicle>
    <vehicle id="car369" type="car_passenger" depart="26082.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car370" type="car_passenger" depart="26100.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car371" type="car_passenger" depart="26118.00">
        <route edges="e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69"/>
    </vehicle>
    <vehicle id="car372" type="car_passenger" depart="26136.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car373" type="car_passenger" depart="26154.00">
        <route edges="e166 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car374" type="car_passenger" depart="26172.00">
        <route edges="e35 e125 e72 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car375" type="car_passenger" depart="26190.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car376" type="car_passenger" depart="26208.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46"/>
    </vehicle>
    <vehicle id="car377" type="car_passenger" depart="26226.00">
        <route edges="-e67 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car378" type="car_passenger" depart="26244.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car379" type="car_passenger" depart="26262.00">
        <route edges="e106 -e104 -e102 -e101 -e97 -e12 e11 e14 e19 -e23"/>
    </vehicle>
    <vehicle id="car380" type="car_passenger" depart="26280.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car381" type="car_passenger" depart="26298.00">
        <route edges="e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366 e26"/>
    </vehicle>
    <vehicle id="car382" type="car_passenger" depart="26316.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 e100"/>
    </vehicle>
    <vehicle id="car383" type="car_passenger" depart="26334.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car384" type="car_passenger" depart="26352.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car385" type="car_passenger" depart="26370.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car386" type="car_passenger" depart="26388.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car387" type="car_passenger" depart="26406.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305 e316"/>
    </vehicle>
    <vehicle id="car388" type="car_passenger" depart="26424.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car389" type="car_passenger" depart="26442.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e280 e279"/>
    </vehicle>
    <vehicle id="car390" type="car_passenger" depart="26460.00">
        <route edges="-e240 e241 e311 e313"/>
    </vehicle>
    <vehicle id="car391" type="car_passenger" depart="26478.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car392" type="car_passenger" depart="26496.00">
        <route edges="e292 -e288 -e287 -e285"/>
    </vehicle>
    <vehicle id="car393" type="car_passenger" depart="26514.00">
        <route edges="e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car394" type="car_passenger" depart="26532.00">
        <route edges="-e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car395" type="car_passenger" depart="26550.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car396" type="car_passenger" depart="26568.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car397" type="car_passenger" depart="26586.00">
        <route edges="-e293 -e291 e292 -e288 -e287 -e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car398" type="car_passenger" depart="26604.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car399" type="car_passenger" depart="26622.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car400" type="car_passenger" depart="26640.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164"/>
    </vehicle>
    <vehicle id="car401" type="car_passenger" depart="26658.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car402" type="car_passenger" depart="26676.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331"/>
    </vehicle>
    <vehicle id="car403" type="car_passenger" depart="26694.00">
        <route edges="e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car404" type="car_passenger" depart="26712.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car405" type="car_passenger" depart="26730.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car406" type="car_passenger" depart="26748.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car407" type="car_passenger" depart="26766.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car408" type="car_passenger" depart="26784.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car409" type="car_passenger" depart="26802.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car410" type="car_passenger" depart="26820.00">
        <route edges="e180 e182 e183 -e67 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car411" type="car_passenger" depart="26838.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car412" type="car_passenger" depart="26856.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205 e207"/>
    </vehicle>
    <vehicle id="car413" type="car_passenger" depart="26874.00">
        <route edges="e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car414" type="car_passenger" depart="26892.00">
        <route edges="e118 e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car415" type="car_passenger" depart="26910.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26"/>
    </vehicle>
    <vehicle id="car416" type="car_passenger" depart="26928.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car417" type="car_passenger" depart="26946.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159"/>
    </vehicle>
    <vehicle id="car418" type="car_passenger" depart="26964.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car419" type="car_passenger" depart="26982.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car420" type="car_passenger" depart="27000.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car421" type="car_passenger" depart="27018.00">
        <route edges="-e301 -e298 e300 -e304 e306 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car422" type="car_passenger" depart="27036.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car423" type="car_passenger" depart="27054.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car424" type="car_passenger" depart="27072.00">
        <route edges="e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car425" type="car_passenger" depart="27090.00">
        <route edges="-e279 e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car426" type="car_passenger" depart="27108.00">
        <route edges="e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car427" type="car_passenger" depart="27126.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car428" type="car_passenger" depart="27144.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car429" type="car_passenger" depart="27162.00">
        <route edges="-e180 e181 e159 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car430" type="car_passenger" depart="27180.00">
        <route edges="e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54 e56"/>
    </vehicle>
    <vehicle id="car431" type="car_passenger" depart="27198.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e13 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car432" type="car_passenger" depart="27216.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car433" type="car_passenger" depart="27234.00">
        <route edges="e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car434" type="car_passenger" depart="27252.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car435" type="car_passenger" depart="27270.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car436" type="car_passenger" depart="27288.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car437" type="car_passenger" depart="27306.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 e363 e192"/>
    </vehicle>
    <vehicle id="car438" type="car_passenger" depart="27324.00">
        <route edges="-e169 e168 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car439" type="car_passenger" depart="27342.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car440" type="car_passenger" depart="27360.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car441" type="car_passenger" depart="27378.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car442" type="car_passenger" depart="27396.00">
        <route edges="e305 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car443" type="car_passenger" depart="27414.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car444" type="car_passenger" depart="27432.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car445" type="car_passenger" depart="27450.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car446" type="car_passenger" depart="27468.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car447" type="car_passenger" depart="27486.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car448" type="car_passenger" depart="27504.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e35 e125 e72"/>
    </vehicle>
    <vehicle id="car449" type="car_passenger" depart="27522.00">
        <route edges="-e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car450" type="car_passenger" depart="27540.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car451" type="car_passenger" depart="27558.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car452" type="car_passenger" depart="27576.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car453" type="car_passenger" depart="27594.00">
        <route edges="-e144 e145 -e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e30 e74"/>
    </vehicle>
    <vehicle id="car454" type="car_passenger" depart="27612.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car455" type="car_passenger" depart="27630.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247 -e249"/>
    </vehicle>
    <vehicle id="car456" type="car_passenger" depart="27648.00">
        <route edges="-e61 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car457" type="car_passenger" depart="27666.00">
        <route edges="e306 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car458" type="car_passenger" depart="27684.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car459" type="car_passenger" depart="27702.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car460" type="car_passenger" depart="27720.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car461" type="car_passenger" depart="27738.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e365 e330"/>
    </vehicle>
    <vehicle id="car462" type="car_passenger" depart="27756.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 e100"/>
    </vehicle>
    <vehicle id="car463" type="car_passenger" depart="27774.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car464" type="car_passenger" depart="27792.00">
        <route edges="e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car465" type="car_passenger" depart="27810.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car466" type="car_passenger" depart="27828.00">
        <route edges="e308 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car467" type="car_passenger" depart="27846.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car468" type="car_passenger" depart="27864.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car469" type="car_passenger" depart="27882.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car470" type="car_passenger" depart="27900.00">
        <route edges="e92 e90 e328 e7 e9"/>
    </vehicle>
    <vehicle id="car471" type="car_passenger" depart="27918.00">
        <route edges="e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car472" type="car_passenger" depart="27936.00">
        <route edges="e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car473" type="car_passenger" depart="27954.00">
        <route edges="e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car474" type="car_passenger" depart="27972.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car475" type="car_passenger" depart="27990.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e356 e180 e182 e183 -e67"/>
    </vehicle>
    <vehicle id="car476" type="car_passenger" depart="28008.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car477" type="car_passenger" depart="28026.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car478" type="car_passenger" depart="28044.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car479" type="car_passenger" depart="28062.00">
        <route edges="e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car480" type="car_passenger" depart="28080.00">
        <route edges="e254 e316 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car481" type="car_passenger" depart="28098.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car482" type="car_passenger" depart="28116.00">
        <route edges="e93 e328 e7 e9 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car483" type="car_passenger" depart="28134.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car484" type="car_passenger" depart="28152.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73"/>
    </vehicle>
    <vehicle id="car485" type="car_passenger" depart="28170.00">
        <route edges="e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car486" type="car_passenger" depart="28188.00">
        <route edges="e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car487" type="car_passenger" depart="28206.00">
        <route edges="e326 e363 e191 e318"/>
    </vehicle>
    <vehicle id="car488" type="car_passenger" depart="28224.00">
        <route edges="-e299 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car489" type="car_passenger" depart="28242.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car490" type="car_passenger" depart="28260.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car491" type="car_passenger" depart="28278.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car492" type="car_passenger" depart="28296.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e212"/>
    </vehicle>
    <vehicle id="car493" type="car_passenger" depart="28314.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366 e26"/>
    </vehicle>
    <vehicle id="car494" type="car_passenger" depart="28332.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car495" type="car_passenger" depart="28350.00">
        <route edges="-e104 -e102 -e101 -e97 -e12 e11 e13 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car496" type="car_passenger" depart="28368.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car497" type="car_passenger" depart="28386.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car498" type="car_passenger" depart="28404.00">
        <route edges="e221 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car499" type="car_passenger" depart="28422.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car500" type="car_passenger" depart="28440.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car501" type="car_passenger" depart="28458.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car502" type="car_passenger" depart="28476.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car503" type="car_passenger" depart="28494.00">
        <route edges="e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car504" type="car_passenger" depart="28512.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car505" type="car_passenger" depart="28530.00">
        <route edges="e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car506" type="car_passenger" depart="28548.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car507" type="car_passenger" depart="28566.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car508" type="car_passenger" depart="28584.00">
        <route edges="e257 -e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car509" type="car_passenger" depart="28602.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car510" type="car_passenger" depart="28620.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car511" type="car_passenger" depart="28638.00">
        <route edges="e63 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car512" type="car_passenger" depart="28656.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car513" type="car_passenger" depart="28674.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e347 e214"/>
    </vehicle>
    <vehicle id="car514" type="car_passenger" depart="28692.00">
        <route edges="e340 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car515" type="car_passenger" depart="28710.00">
        <route edges="e78 e123 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car516" type="car_passenger" depart="28728.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car517" type="car_passenger" depart="28746.00">
        <route edges="e259 -e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car518" type="car_passenger" depart="28764.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car519" type="car_passenger" depart="28782.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car520" type="car_passenger" depart="28800.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car521" type="car_passenger" depart="28818.00">
        <route edges="-e130 e131 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car522" type="car_passenger" depart="28836.00">
        <route edges="e319 -e193 e194 e195 e324 e338 e163 e164 e160"/>
    </vehicle>
    <vehicle id="car523" type="car_passenger" depart="28854.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car524" type="car_passenger" depart="28872.00">
        <route edges="e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5"/>
    </vehicle>
    <vehicle id="car525" type="car_passenger" depart="28890.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car526" type="car_passenger" depart="28908.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car527" type="car_passenger" depart="28926.00">
        <route edges="-e294 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car528" type="car_passenger" depart="28944.00">
        <route edges="-e141 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car529" type="car_passenger" depart="28962.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138"/>
    </vehicle>
    <vehicle id="car530" type="car_passenger" depart="28980.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car531" type="car_passenger" depart="28998.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car532" type="car_passenger" depart="29016.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car533" type="car_passenger" depart="29034.00">
        <route edges="e169 e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car534" type="car_passenger" depart="29052.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car535" type="car_passenger" depart="29070.00">
        <route edges="e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car536" type="car_passenger" depart="29088.00">
        <route edges="e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car537" type="car_passenger" depart="29106.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car538" type="car_passenger" depart="29124.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45 e60 e64 e177 -e169"/>
    </vehicle>
    <vehicle id="car539" type="car_passenger" depart="29142.00">
        <route edges="-e243 -e240 -e238"/>
    </vehicle>
    <vehicle id="car540" type="car_passenger" depart="29160.00">
        <route edges="e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car541" type="car_passenger" depart="29178.00">
        <route edges="e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car542" type="car_passenger" depart="29196.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car543" type="car_passenger" depart="29214.00">
        <route edges="e221 e223 e224 e226 e250 e251 e315 e254 e317"/>
    </vehicle>
    <vehicle id="car544" type="car_passenger" depart="29232.00">
        <route edges="e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car545" type="car_passenger" depart="29250.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car546" type="car_passenger" depart="29268.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e238"/>
    </vehicle>
    <vehicle id="car547" type="car_passenger" depart="29286.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car548" type="car_passenger" depart="29304.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car549" type="car_passenger" depart="29322.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10"/>
    </vehicle>
    <vehicle id="car550" type="car_passenger" depart="29340.00">
        <route edges="e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e99"/>
    </vehicle>
    <vehicle id="car551" type="car_passenger" depart="29358.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car552" type="car_passenger" depart="29376.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car553" type="car_passenger" depart="29394.00">
        <route edges="e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car554" type="car_passenger" depart="29412.00">
        <route edges="-e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car555" type="car_passenger" depart="29430.00">
        <route edges="e344 e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car556" type="car_passenger" depart="29448.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car557" type="car_passenger" depart="29466.00">
        <route edges="-e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car558" type="car_passenger" depart="29484.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car559" type="car_passenger" depart="29502.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car560" type="car_passenger" depart="29520.00">
        <route edges="e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car561" type="car_passenger" depart="29538.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car562" type="car_passenger" depart="29556.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191"/>
    </vehicle>
    <vehicle id="car563" type="car_passenger" depart="29574.00">
        <route edges="e167 e178 e332 e187 e357 -e150 e149 e140 e141 e143 e144"/>
    </vehicle>
    <vehicle id="car564" type="car_passenger" depart="29592.00">
        <route edges="e178 e332 e187 e356 e180 e182 e183 -e67 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car565" type="car_passenger" depart="29610.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car566" type="car_passenger" depart="29628.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car567" type="car_passenger" depart="29646.00">
        <route edges="e119 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car568" type="car_passenger" depart="29664.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car569" type="car_passenger" depart="29682.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car570" type="car_passenger" depart="29700.00">
        <route edges="e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car571" type="car_passenger" depart="29718.00">
        <route edges="e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341"/>
    </vehicle>
    <vehicle id="car572" type="car_passenger" depart="29736.00">
        <route edges="-e18 -e16 e15 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car573" type="car_passenger" depart="29754.00">
        <route edges="e296 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car574" type="car_passenger" depart="29772.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 -e190"/>
    </vehicle>
    <vehicle id="car575" type="car_passenger" depart="29790.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car576" type="car_passenger" depart="29808.00">
        <route edges="-e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car577" type="car_passenger" depart="29826.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car578" type="car_passenger" depart="29844.00">
        <route edges="e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172"/>
    </vehicle>
    <vehicle id="car579" type="car_passenger" depart="29862.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car580" type="car_passenger" depart="29880.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e160"/>
    </vehicle>
    <vehicle id="car581" type="car_passenger" depart="29898.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car582" type="car_passenger" depart="29916.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car583" type="car_passenger" depart="29934.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car584" type="car_passenger" depart="29952.00">
        <route edges="-e132 e133 e139 -e154 -e151 e152 e157 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car585" type="car_passenger" depart="29970.00">
        <route edges="e221 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46"/>
    </vehicle>
    <vehicle id="car586" type="car_passenger" depart="29988.00">
        <route edges="e199 e200 e350 e347 e214 e326 e363 e191"/>
    </vehicle>
    <vehicle id="car587" type="car_passenger" depart="30006.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41"/>
    </vehicle>
    <vehicle id="car588" type="car_passenger" depart="30024.00">
        <route edges="e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car589" type="car_passenger" depart="30042.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e28"/>
    </vehicle>
    <vehicle id="car590" type="car_passenger" depart="30060.00">
        <route edges="-e221 e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car591" type="car_passenger" depart="30078.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car592" type="car_passenger" depart="30096.00">
        <route edges="e188 e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car593" type="car_passenger" depart="30114.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car594" type="car_passenger" depart="30132.00">
        <route edges="e106 -e104 -e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car595" type="car_passenger" depart="30150.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car596" type="car_passenger" depart="30168.00">
        <route edges="e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car597" type="car_passenger" depart="30186.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car598" type="car_passenger" depart="30204.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car599" type="car_passenger" depart="30222.00">
        <route edges="e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e269"/>
    </vehicle>
    <vehicle id="car600" type="car_passenger" depart="30240.00">
        <route edges="e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car601" type="car_passenger" depart="30258.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car602" type="car_passenger" depart="30276.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car603" type="car_passenger" depart="30294.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car604" type="car_passenger" depart="30312.00">
        <route edges="-e64 e62 e43 e45"/>
    </vehicle>
    <vehicle id="car605" type="car_passenger" depart="30330.00">
        <route edges="e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326"/>
    </vehicle>
    <vehicle id="car606" type="car_passenger" depart="30348.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car607" type="car_passenger" depart="30366.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car608" type="car_passenger" depart="30384.00">
        <route edges="e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car609" type="car_passenger" depart="30402.00">
        <route edges="e15 e344"/>
    </vehicle>
    <vehicle id="car610" type="car_passenger" depart="30420.00">
        <route edges="e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car611" type="car_passenger" depart="30438.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car612" type="car_passenger" depart="30456.00">
        <route edges="-e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car613" type="car_passenger" depart="30474.00">
        <route edges="e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car614" type="car_passenger" depart="30492.00">
        <route edges="-e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car615" type="car_passenger" depart="30510.00">
        <route edges="-e170 e171 e172 e174 -e61 e60 e63 e66"/>
    </vehicle>
    <vehicle id="car616" type="car_passenger" depart="30528.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car617" type="car_passenger" depart="30546.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car618" type="car_passenger" depart="30564.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car619" type="car_passenger" depart="30582.00">
        <route edges="e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car620" type="car_passenger" depart="30600.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car621" type="car_passenger" depart="30618.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car622" type="car_passenger" depart="30636.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car623" type="car_passenger" depart="30654.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car624" type="car_passenger" depart="30672.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car625" type="car_passenger" depart="30690.00">
        <route edges="e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car626" type="car_passenger" depart="30708.00">
        <route edges="e248 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197 e198"/>
    </vehicle>
    <vehicle id="car627" type="car_passenger" depart="30726.00">
        <route edges="-e64 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 e139 -e137"/>
    </vehicle>
    <vehicle id="car628" type="car_passenger" depart="30744.00">
        <route edges="e121 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e342"/>
    </vehicle>
    <vehicle id="car629" type="car_passenger" depart="30762.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car630" type="car_passenger" depart="30780.00">
        <route edges="-e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car631" type="car_passenger" depart="30798.00">
        <route edges="e297 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car632" type="car_passenger" depart="30816.00">
        <route edges="e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45"/>
    </vehicle>
    <vehicle id="car633" type="car_passenger" depart="30834.00">
        <route edges="e150 e158 e356 e180 e182 e183 -e67 e66 e70"/>
    </vehicle>
    <vehicle id="car634" type="car_passenger" depart="30852.00">
        <route edges="e297 -e226 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car635" type="car_passenger" depart="30870.00">
        <route edges="e281 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car636" type="car_passenger" depart="30888.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car637" type="car_passenger" depart="30906.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car638" type="car_passenger" depart="30924.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77"/>
    </vehicle>
    <vehicle id="car639" type="car_passenger" depart="30942.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car640" type="car_passenger" depart="30960.00">
        <route edges="e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car641" type="car_passenger" depart="30978.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300"/>
    </vehicle>
    <vehicle id="car642" type="car_passenger" depart="30996.00">
        <route edges="e78 e123 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car643" type="car_passenger" depart="31014.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car644" type="car_passenger" depart="31032.00">
        <route edges="e259 -e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car645" type="car_passenger" depart="31050.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car646" type="car_passenger" depart="31068.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31"/>
    </vehicle>
    <vehicle id="car647" type="car_passenger" depart="31086.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car648" type="car_passenger" depart="31104.00">
        <route edges="e249 -e247 -e244 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car649" type="car_passenger" depart="31122.00">
        <route edges="-e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car650" type="car_passenger" depart="31140.00">
        <route edges="e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car651" type="car_passenger" depart="31158.00">
        <route edges="e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car652" type="car_passenger" depart="31176.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car653" type="car_passenger" depart="31194.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car654" type="car_passenger" depart="31212.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car655" type="car_passenger" depart="31230.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car656" type="car_passenger" depart="31248.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car657" type="car_passenger" depart="31266.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car658" type="car_passenger" depart="31284.00">
        <route edges="e59 -e44 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car659" type="car_passenger" depart="31302.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car660" type="car_passenger" depart="31320.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car661" type="car_passenger" depart="31338.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car662" type="car_passenger" depart="31356.00">
        <route edges="e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car663" type="car_passenger" depart="31374.00">
        <route edges="e31 e32 e34 e36"/>
    </vehicle>
    <vehicle id="car664" type="car_passenger" depart="31392.00">
        <route edges="e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car665" type="car_passenger" depart="31410.00">
        <route edges="e13 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car666" type="car_passenger" depart="31428.00">
        <route edges="e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car667" type="car_passenger" depart="31446.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e35"/>
    </vehicle>
    <vehicle id="car668" type="car_passenger" depart="31464.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car669" type="car_passenger" depart="31482.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car670" type="car_passenger" depart="31500.00">
        <route edges="e208 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car671" type="car_passenger" depart="31518.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306"/>
    </vehicle>
    <vehicle id="car672" type="car_passenger" depart="31536.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car673" type="car_passenger" depart="31554.00">
        <route edges="e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car674" type="car_passenger" depart="31572.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153 e155"/>
    </vehicle>
    <vehicle id="car675" type="car_passenger" depart="31590.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 -e101"/>
    </vehicle>
    <vehicle id="car676" type="car_passenger" depart="31608.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car677" type="car_passenger" depart="31626.00">
        <route edges="e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car678" type="car_passenger" depart="31644.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car679" type="car_passenger" depart="31662.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206 e203"/>
    </vehicle>
    <vehicle id="car680" type="car_passenger" depart="31680.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car681" type="car_passenger" depart="31698.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car682" type="car_passenger" depart="31716.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e116 e117 e39"/>
    </vehicle>
    <vehicle id="car683" type="car_passenger" depart="31734.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car684" type="car_passenger" depart="31752.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car685" type="car_passenger" depart="31770.00">
        <route edges="e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218"/>
    </vehicle>
    <vehicle id="car686" type="car_passenger" depart="31788.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car687" type="car_passenger" depart="31806.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car688" type="car_passenger" depart="31824.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car689" type="car_passenger" depart="31842.00">
        <route edges="e149 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car690" type="car_passenger" depart="31860.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car691" type="car_passenger" depart="31878.00">
        <route edges="e65 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car692" type="car_passenger" depart="31896.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car693" type="car_passenger" depart="31914.00">
        <route edges="e203 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car694" type="car_passenger" depart="31932.00">
        <route edges="e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car695" type="car_passenger" depart="31950.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car696" type="car_passenger" depart="31968.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197"/>
    </vehicle>
    <vehicle id="car697" type="car_passenger" depart="31986.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car698" type="car_passenger" depart="32004.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car699" type="car_passenger" depart="32022.00">
        <route edges="e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car700" type="car_passenger" depart="32040.00">
        <route edges="-e189 e188 e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 -e178"/>
    </vehicle>
    <vehicle id="car701" type="car_passenger" depart="32058.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car702" type="car_passenger" depart="32076.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car703" type="car_passenger" depart="32094.00">
        <route edges="-e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car704" type="car_passenger" depart="32112.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car705" type="car_passenger" depart="32130.00">
        <route edges="-e257 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car706" type="car_passenger" depart="32148.00">
        <route edges="e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car707" type="car_passenger" depart="32166.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car708" type="car_passenger" depart="32184.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e238"/>
    </vehicle>
    <vehicle id="car709" type="car_passenger" depart="32202.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car710" type="car_passenger" depart="32220.00">
        <route edges="e284 e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car711" type="car_passenger" depart="32238.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car712" type="car_passenger" depart="32256.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 -e21"/>
    </vehicle>
    <vehicle id="car713" type="car_passenger" depart="32274.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car714" type="car_passenger" depart="32292.00">
        <route edges="e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car715" type="car_passenger" depart="32310.00">
        <route edges="e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car716" type="car_passenger" depart="32328.00">
        <route edges="e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car717" type="car_passenger" depart="32346.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 -e190"/>
    </vehicle>
    <vehicle id="car718" type="car_passenger" depart="32364.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car719" type="car_passenger" depart="32382.00">
        <route edges="e136 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car720" type="car_passenger" depart="32400.00">
        <route edges="e317 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car721" type="car_passenger" depart="32418.00">
        <route edges="e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254 e316"/>
    </vehicle>
    <vehicle id="car722" type="car_passenger" depart="32436.00">
        <route edges="e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car723" type="car_passenger" depart="32454.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car724" type="car_passenger" depart="32472.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 e333"/>
    </vehicle>
    <vehicle id="car725" type="car_passenger" depart="32490.00">
        <route edges="-e154 -e151 e152 e157 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car726" type="car_passenger" depart="32508.00">
        <route edges="e188 e190 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car727" type="car_passenger" depart="32526.00">
        <route edges="e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car728" type="car_passenger" depart="32544.00">
        <route edges="-e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car729" type="car_passenger" depart="32562.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43"/>
    </vehicle>
    <vehicle id="car730" type="car_passenger" depart="32580.00">
        <route edges="-e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car731" type="car_passenger" depart="32598.00">
        <route edges="e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car732" type="car_passenger" depart="32616.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car733" type="car_passenger" depart="32634.00">
        <route edges="e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car734" type="car_passenger" depart="32652.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car735" type="car_passenger" depart="32670.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car736" type="car_passenger" depart="32688.00">
        <route edges="e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car737" type="car_passenger" depart="32706.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car738" type="car_passenger" depart="32724.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e35 e125"/>
    </vehicle>
    <vehicle id="car739" type="car_passenger" depart="32742.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203"/>
    </vehicle>
    <vehicle id="car740" type="car_passenger" depart="32760.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car741" type="car_passenger" depart="32778.00">
        <route edges="-e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car742" type="car_passenger" depart="32796.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car743" type="car_passenger" depart="32814.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205"/>
    </vehicle>
    <vehicle id="car744" type="car_passenger" depart="32832.00">
        <route edges="-e306 e305 e316 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car745" type="car_passenger" depart="32850.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car746" type="car_passenger" depart="32868.00">
        <route edges="-e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54"/>
    </vehicle>
    <vehicle id="car747" type="car_passenger" depart="32886.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159"/>
    </vehicle>
    <vehicle id="car748" type="car_passenger" depart="32904.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car749" type="car_passenger" depart="32922.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car750" type="car_passenger" depart="32940.00">
        <route edges="-e304 e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car751" type="car_passenger" depart="32958.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e365"/>
    </vehicle>
    <vehicle id="car752" type="car_passenger" depart="32976.00">
        <route edges="e188 e190 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car753" type="car_passenger" depart="32994.00">
        <route edges="-e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car754" type="car_passenger" depart="33012.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347"/>
    </vehicle>
    <vehicle id="car755" type="car_passenger" depart="33030.00">
        <route edges="e170 e358 e352 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car756" type="car_passenger" depart="33048.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car757" type="car_passenger" depart="33066.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car758" type="car_passenger" depart="33084.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car759" type="car_passenger" depart="33102.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car760" type="car_passenger" depart="33120.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203"/>
    </vehicle>
    <vehicle id="car761" type="car_passenger" depart="33138.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car762" type="car_passenger" depart="33156.00">
        <route edges="e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car763" type="car_passenger" depart="33174.00">
        <route edges="e252 e297 -e226 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car764" type="car_passenger" depart="33192.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car765" type="car_passenger" depart="33210.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car766" type="car_passenger" depart="33228.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car767" type="car_passenger" depart="33246.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e64"/>
    </vehicle>
    <vehicle id="car768" type="car_passenger" depart="33264.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54 e56"/>
    </vehicle>
    <vehicle id="car769" type="car_passenger" depart="33282.00">
        <route edges="e187 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 -e189"/>
    </vehicle>
    <vehicle id="car770" type="car_passenger" depart="33300.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351 -e170 e171 e172 e174"/>
    </vehicle>
    <vehicle id="car771" type="car_passenger" depart="33318.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car772" type="car_passenger" depart="33336.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car773" type="car_passenger" depart="33354.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car774" type="car_passenger" depart="33372.00">
        <route edges="e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car775" type="car_passenger" depart="33390.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e336 e169"/>
    </vehicle>
    <vehicle id="car776" type="car_passenger" depart="33408.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car777" type="car_passenger" depart="33426.00">
        <route edges="e168 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car778" type="car_passenger" depart="33444.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car779" type="car_passenger" depart="33462.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car780" type="car_passenger" depart="33480.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73"/>
    </vehicle>
    <vehicle id="car781" type="car_passenger" depart="33498.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e220"/>
    </vehicle>
    <vehicle id="car782" type="car_passenger" depart="33516.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car783" type="car_passenger" depart="33534.00">
        <route edges="e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car784" type="car_passenger" depart="33552.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car785" type="car_passenger" depart="33570.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car786" type="car_passenger" depart="33588.00">
        <route edges="e340 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car787" type="car_passenger" depart="33606.00">
        <route edges="e187 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car788" type="car_passenger" depart="33624.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car789" type="car_passenger" depart="33642.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331"/>
    </vehicle>
    <vehicle id="car790" type="car_passenger" depart="33660.00">
        <route edges="e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car791" type="car_passenger" depart="33678.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car792" type="car_passenger" depart="33696.00">
        <route edges="-e296 e297 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car793" type="car_passenger" depart="33714.00">
        <route edges="e296 e300 e315 e254"/>
    </vehicle>
    <vehicle id="car794" type="car_passenger" depart="33732.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car795" type="car_passenger" depart="33750.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59"/>
    </vehicle>
    <vehicle id="car796" type="car_passenger" depart="33768.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car797" type="car_passenger" depart="33786.00">
        <route edges="e173 e170 e358 e352 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car798" type="car_passenger" depart="33804.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car799" type="car_passenger" depart="33822.00">
        <route edges="e222 -e282 e283 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car800" type="car_passenger" depart="33840.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car801" type="car_passenger" depart="33858.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car802" type="car_passenger" depart="33876.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car803" type="car_passenger" depart="33894.00">
        <route edges="e256 e363 e191 -e193 e194 e195 e322"/>
    </vehicle>
    <vehicle id="car804" type="car_passenger" depart="33912.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car805" type="car_passenger" depart="33930.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car806" type="car_passenger" depart="33948.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car807" type="car_passenger" depart="33966.00">
        <route edges="-e284 -e222 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car808" type="car_passenger" depart="33984.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car809" type="car_passenger" depart="34002.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car810" type="car_passenger" depart="34020.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car811" type="car_passenger" depart="34038.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car812" type="car_passenger" depart="34056.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car813" type="car_passenger" depart="34074.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car814" type="car_passenger" depart="34092.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car815" type="car_passenger" depart="34110.00">
        <route edges="-e33 e32 e34 e36 e38"/>
    </vehicle>
    <vehicle id="car816" type="car_passenger" depart="34128.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car817" type="car_passenger" depart="34146.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car818" type="car_passenger" depart="34164.00">
        <route edges="-e104 -e102 -e101 -e97"/>
    </vehicle>
    <vehicle id="car819" type="car_passenger" depart="34182.00">
        <route edges="e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car820" type="car_passenger" depart="34200.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157"/>
    </vehicle>
    <vehicle id="car821" type="car_passenger" depart="34218.00">
        <route edges="e213 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car822" type="car_passenger" depart="34236.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car823" type="car_passenger" depart="34254.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car824" type="car_passenger" depart="34272.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car825" type="car_passenger" depart="34290.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car826" type="car_passenger" depart="34308.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car827" type="car_passenger" depart="34326.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car828" type="car_passenger" depart="34344.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car829" type="car_passenger" depart="34362.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254"/>
    </vehicle>
    <vehicle id="car830" type="car_passenger" depart="34380.00">
        <route edges="e101 e102 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e361"/>
    </vehicle>
    <vehicle id="car831" type="car_passenger" depart="34398.00">
        <route edges="-e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car832" type="car_passenger" depart="34416.00">
        <route edges="e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car833" type="car_passenger" depart="34434.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car834" type="car_passenger" depart="34452.00">
        <route edges="-e21 e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car835" type="car_passenger" depart="34470.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car836" type="car_passenger" depart="34488.00">
        <route edges="e183 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car837" type="car_passenger" depart="34506.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car838" type="car_passenger" depart="34524.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car839" type="car_passenger" depart="34542.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car840" type="car_passenger" depart="34560.00">
        <route edges="e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e325"/>
    </vehicle>
    <vehicle id="car841" type="car_passenger" depart="34578.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car842" type="car_passenger" depart="34596.00">
        <route edges="e168 e352 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car843" type="car_passenger" depart="34614.00">
        <route edges="e1 e2 e3 e5 e7 e8 e10 e11 e13 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car844" type="car_passenger" depart="34632.00">
        <route edges="e127 e129 e135 e137 -e154"/>
    </vehicle>
    <vehicle id="car845" type="car_passenger" depart="34650.00">
        <route edges="e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car846" type="car_passenger" depart="34668.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car847" type="car_passenger" depart="34686.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car848" type="car_passenger" depart="34704.00">
        <route edges="-e284 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205 e207"/>
    </vehicle>
    <vehicle id="car849" type="car_passenger" depart="34722.00">
        <route edges="e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42"/>
    </vehicle>
    <vehicle id="car850" type="car_passenger" depart="34740.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140"/>
    </vehicle>
    <vehicle id="car851" type="car_passenger" depart="34758.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car852" type="car_passenger" depart="34776.00">
        <route edges="e162 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car853" type="car_passenger" depart="34794.00">
        <route edges="-e189 e188 e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car854" type="car_passenger" depart="34812.00">
        <route edges="e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41"/>
    </vehicle>
    <vehicle id="car855" type="car_passenger" depart="34830.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car856" type="car_passenger" depart="34848.00">
        <route edges="e21 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335"/>
    </vehicle>
    <vehicle id="car857" type="car_passenger" depart="34866.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car858" type="car_passenger" depart="34884.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car859" type="car_passenger" depart="34902.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car860" type="car_passenger" depart="34920.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car861" type="car_passenger" depart="34938.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149"/>
    </vehicle>
    <vehicle id="car862" type="car_passenger" depart="34956.00">
        <route edges="e0 e1 e2 e3 e5 e7 e9"/>
    </vehicle>
    <vehicle id="car863" type="car_passenger" depart="34974.00">
        <route edges="e130 e133 e139 -e154 -e151 e152 e157 e77 e78 e122 -e21 e22 e99"/>
    </vehicle>
    <vehicle id="car864" type="car_passenger" depart="34992.00">
        <route edges="e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car865" type="car_passenger" depart="35010.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car866" type="car_passenger" depart="35028.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car867" type="car_passenger" depart="35046.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car868" type="car_passenger" depart="35064.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car869" type="car_passenger" depart="35082.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car870" type="car_passenger" depart="35100.00">
        <route edges="e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car871" type="car_passenger" depart="35118.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car872" type="car_passenger" depart="35136.00">
        <route edges="e296 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car873" type="car_passenger" depart="35154.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car874" type="car_passenger" depart="35172.00">
        <route edges="e177 -e169 e168 e351 -e170 e171"/>
    </vehicle>
    <vehicle id="car875" type="car_passenger" depart="35190.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car876" type="car_passenger" depart="35208.00">
        <route edges="e20 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car877" type="car_passenger" depart="35226.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car878" type="car_passenger" depart="35244.00">
        <route edges="-e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car879" type="car_passenger" depart="35262.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car880" type="car_passenger" depart="35280.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car881" type="car_passenger" depart="35298.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car882" type="car_passenger" depart="35316.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car883" type="car_passenger" depart="35334.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car884" type="car_passenger" depart="35352.00">
        <route edges="e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car885" type="car_passenger" depart="35370.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car886" type="car_passenger" depart="35388.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car887" type="car_passenger" depart="35406.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car888" type="car_passenger" depart="35424.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car889" type="car_passenger" depart="35442.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347"/>
    </vehicle>
    <vehicle id="car890" type="car_passenger" depart="35460.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e186"/>
    </vehicle>
    <vehicle id="car891" type="car_passenger" depart="35478.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car892" type="car_passenger" depart="35496.00">
        <route edges="e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49"/>
    </vehicle>
    <vehicle id="car893" type="car_passenger" depart="35514.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car894" type="car_passenger" depart="35532.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car895" type="car_passenger" depart="35550.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car896" type="car_passenger" depart="35568.00">
        <route edges="e79 e175 e29 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car897" type="car_passenger" depart="35586.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222"/>
    </vehicle>
    <vehicle id="car898" type="car_passenger" depart="35604.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car899" type="car_passenger" depart="35622.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car900" type="car_passenger" depart="35640.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car901" type="car_passenger" depart="35658.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car902" type="car_passenger" depart="35676.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car903" type="car_passenger" depart="35694.00">
        <route edges="-e91 e92 e90 e328 e7 e9 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car904" type="car_passenger" depart="35712.00">
        <route edges="e112 -e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car905" type="car_passenger" depart="35730.00">
        <route edges="e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car906" type="car_passenger" depart="35748.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car907" type="car_passenger" depart="35766.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car908" type="car_passenger" depart="35784.00">
        <route edges="e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car909" type="car_passenger" depart="35802.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car910" type="car_passenger" depart="35820.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car911" type="car_passenger" depart="35838.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car912" type="car_passenger" depart="35856.00">
        <route edges="e93 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119"/>
    </vehicle>
    <vehicle id="car913" type="car_passenger" depart="35874.00">
        <route edges="e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car914" type="car_passenger" depart="35892.00">
        <route edges="e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car915" type="car_passenger" depart="35910.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car916" type="car_passenger" depart="35928.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car917" type="car_passenger" depart="35946.00">
        <route edges="e211 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car918" type="car_passenger" depart="35964.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197"/>
    </vehicle>
    <vehicle id="car919" type="car_passenger" depart="35982.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car920" type="car_passenger" depart="36000.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car921" type="car_passenger" depart="36018.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 e318"/>
    </vehicle>
    <vehicle id="car922" type="car_passenger" depart="36036.00">
        <route edges="e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car923" type="car_passenger" depart="36054.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car924" type="car_passenger" depart="36072.00">
        <route edges="e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309"/>
    </vehicle>
    <vehicle id="car925" type="car_passenger" depart="36090.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car926" type="car_passenger" depart="36108.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e317"/>
    </vehicle>
    <vehicle id="car927" type="car_passenger" depart="36126.00">
        <route edges="-e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car928" type="car_passenger" depart="36144.00">
        <route edges="e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car929" type="car_passenger" depart="36162.00">
        <route edges="e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car930" type="car_passenger" depart="36180.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car931" type="car_passenger" depart="36198.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car932" type="car_passenger" depart="36216.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e289"/>
    </vehicle>
    <vehicle id="car933" type="car_passenger" depart="36234.00">
        <route edges="e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car934" type="car_passenger" depart="36252.00">
        <route edges="e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car935" type="car_passenger" depart="36270.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car936" type="car_passenger" depart="36288.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car937" type="car_passenger" depart="36306.00">
        <route edges="-e306 e305 e316 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car938" type="car_passenger" depart="36324.00">
        <route edges="e189 e325 e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car939" type="car_passenger" depart="36342.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car940" type="car_passenger" depart="36360.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car941" type="car_passenger" depart="36378.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car942" type="car_passenger" depart="36396.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car943" type="car_passenger" depart="36414.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car944" type="car_passenger" depart="36432.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e322"/>
    </vehicle>
    <vehicle id="car945" type="car_passenger" depart="36450.00">
        <route edges="e356 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car946" type="car_passenger" depart="36468.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car947" type="car_passenger" depart="36486.00">
        <route edges="e206 e203 e353 e347"/>
    </vehicle>
    <vehicle id="car948" type="car_passenger" depart="36504.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car949" type="car_passenger" depart="36522.00">
        <route edges="e189 e325 e213"/>
    </vehicle>
    <vehicle id="car950" type="car_passenger" depart="36540.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car951" type="car_passenger" depart="36558.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car952" type="car_passenger" depart="36576.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car953" type="car_passenger" depart="36594.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31"/>
    </vehicle>
    <vehicle id="car954" type="car_passenger" depart="36612.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car955" type="car_passenger" depart="36630.00">
        <route edges="-e189 e188 e190 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car956" type="car_passenger" depart="36648.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car957" type="car_passenger" depart="36666.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car958" type="car_passenger" depart="36684.00">
        <route edges="e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78"/>
    </vehicle>
    <vehicle id="car959" type="car_passenger" depart="36702.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car960" type="car_passenger" depart="36720.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car961" type="car_passenger" depart="36738.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car962" type="car_passenger" depart="36756.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car963" type="car_passenger" depart="36774.00">
        <route edges="e353 e345 e202 -e200 e201 -e197 e198 e163"/>
    </vehicle>
    <vehicle id="car964" type="car_passenger" depart="36792.00">
        <route edges="e20 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car965" type="car_passenger" depart="36810.00">
        <route edges="e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car966" type="car_passenger" depart="36828.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car967" type="car_passenger" depart="36846.00">
        <route edges="e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car968" type="car_passenger" depart="36864.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141 e143 e144"/>
    </vehicle>
    <vehicle id="car969" type="car_passenger" depart="36882.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car970" type="car_passenger" depart="36900.00">
        <route edges="-e302 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car971" type="car_passenger" depart="36918.00">
        <route edges="-e293 -e291 e292 -e288 e289 -e221 e222 e284"/>
    </vehicle>
    <vehicle id="car972" type="car_passenger" depart="36936.00">
        <route edges="e248 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e212"/>
    </vehicle>
    <vehicle id="car973" type="car_passenger" depart="36954.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car974" type="car_passenger" depart="36972.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e62"/>
    </vehicle>
    <vehicle id="car975" type="car_passenger" depart="36990.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car976" type="car_passenger" depart="37008.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e28"/>
    </vehicle>
    <vehicle id="car977" type="car_passenger" depart="37026.00">
        <route edges="e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car978" type="car_passenger" depart="37044.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car979" type="car_passenger" depart="37062.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car980" type="car_passenger" depart="37080.00">
        <route edges="e251 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car981" type="car_passenger" depart="37098.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car982" type="car_passenger" depart="37116.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car983" type="car_passenger" depart="37134.00">
        <route edges="e10 e11 e13 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car984" type="car_passenger" depart="37152.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car985" type="car_passenger" depart="37170.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car986" type="car_passenger" depart="37188.00">
        <route edges="e338 e163 e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car987" type="car_passenger" depart="37206.00">
        <route edges="e23 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car988" type="car_passenger" depart="37224.00">
        <route edges="-e299 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car989" type="car_passenger" depart="37242.00">
        <route edges="e164 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car990" type="car_passenger" depart="37260.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car991" type="car_passenger" depart="37278.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car992" type="car_passenger" depart="37296.00">
        <route edges="-e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car993" type="car_passenger" depart="37314.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e361"/>
    </vehicle>
    <vehicle id="car994" type="car_passenger" depart="37332.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car995" type="car_passenger" depart="37350.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car996" type="car_passenger" depart="37368.00">
        <route edges="e32 e35 e125 e72 e74 e75 e77 e78 e123 e124 e28 e100"/>
    </vehicle>
    <vehicle id="car997" type="car_passenger" depart="37386.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car998" type="car_passenger" depart="37404.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car999" type="car_passenger" depart="37422.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car1000" type="car_passenger" depart="37440.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331"/>
    </vehicle>
    <vehicle id="car1001" type="car_passenger" depart="37458.00">
        <route edges="-e257 e256 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car1002" type="car_passenger" depart="37476.00">
        <route edges="e146 -e70 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car1003" type="car_passenger" depart="37494.00">
        <route edges="e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car1004" type="car_passenger" depart="37512.00">
        <route edges="e345 e202 -e200 e201 -e197"/>
    </vehicle>
    <vehicle id="car1005" type="car_passenger" depart="37530.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car1006" type="car_passenger" depart="37548.00">
        <route edges="e93 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car1007" type="car_passenger" depart="37566.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e69"/>
    </vehicle>
    <vehicle id="car1008" type="car_passenger" depart="37584.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car1009" type="car_passenger" depart="37602.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car1010" type="car_passenger" depart="37620.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car1011" type="car_passenger" depart="37638.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1012" type="car_passenger" depart="37656.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car1013" type="car_passenger" depart="37674.00">
        <route edges="e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car1014" type="car_passenger" depart="37692.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car1015" type="car_passenger" depart="37710.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car1016" type="car_passenger" depart="37728.00">
        <route edges="e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car1017" type="car_passenger" depart="37746.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1018" type="car_passenger" depart="37764.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168"/>
    </vehicle>
    <vehicle id="car1019" type="car_passenger" depart="37782.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car1020" type="car_passenger" depart="37800.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e365 e330"/>
    </vehicle>
    <vehicle id="car1021" type="car_passenger" depart="37818.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 -e101"/>
    </vehicle>
    <vehicle id="car1022" type="car_passenger" depart="37836.00">
        <route edges="-e104 -e102 -e101 -e97 -e12 e11 e14 e19 e365 e330"/>
    </vehicle>
    <vehicle id="car1023" type="car_passenger" depart="37854.00">
        <route edges="e350 e347"/>
    </vehicle>
    <vehicle id="car1024" type="car_passenger" depart="37872.00">
        <route edges="e69 e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car1025" type="car_passenger" depart="37890.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car1026" type="car_passenger" depart="37908.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car1027" type="car_passenger" depart="37926.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car1028" type="car_passenger" depart="37944.00">
        <route edges="-e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1029" type="car_passenger" depart="37962.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e349"/>
    </vehicle>
    <vehicle id="car1030" type="car_passenger" depart="37980.00">
        <route edges="e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car1031" type="car_passenger" depart="37998.00">
        <route edges="e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car1032" type="car_passenger" depart="38016.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car1033" type="car_passenger" depart="38034.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 -e189 e188"/>
    </vehicle>
    <vehicle id="car1034" type="car_passenger" depart="38052.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1035" type="car_passenger" depart="38070.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car1036" type="car_passenger" depart="38088.00">
        <route edges="e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car1037" type="car_passenger" depart="38106.00">
        <route edges="e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car1038" type="car_passenger" depart="38124.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car1039" type="car_passenger" depart="38142.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car1040" type="car_passenger" depart="38160.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car1041" type="car_passenger" depart="38178.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car1042" type="car_passenger" depart="38196.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car1043" type="car_passenger" depart="38214.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car1044" type="car_passenger" depart="38232.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159"/>
    </vehicle>
    <vehicle id="car1045" type="car_passenger" depart="38250.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car1046" type="car_passenger" depart="38268.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car1047" type="car_passenger" depart="38286.00">
        <route edges="e197 e199 e200 e350 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car1048" type="car_passenger" depart="38304.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1049" type="car_passenger" depart="38322.00">
        <route edges="e364 e217 e219"/>
    </vehicle>
    <vehicle id="car1050" type="car_passenger" depart="38340.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e137"/>
    </vehicle>
    <vehicle id="car1051" type="car_passenger" depart="38358.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car1052" type="car_passenger" depart="38376.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car1053" type="car_passenger" depart="38394.00">
        <route edges="e193 -e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66"/>
    </vehicle>
    <vehicle id="car1054" type="car_passenger" depart="38412.00">
        <route edges="e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1055" type="car_passenger" depart="38430.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55"/>
    </vehicle>
    <vehicle id="car1056" type="car_passenger" depart="38448.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305 e316"/>
    </vehicle>
    <vehicle id="car1057" type="car_passenger" depart="38466.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1058" type="car_passenger" depart="38484.00">
        <route edges="e358 e352 e336"/>
    </vehicle>
    <vehicle id="car1059" type="car_passenger" depart="38502.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car1060" type="car_passenger" depart="38520.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car1061" type="car_passenger" depart="38538.00">
        <route edges="e146 -e70 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1062" type="car_passenger" depart="38556.00">
        <route edges="e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car1063" type="car_passenger" depart="38574.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car1064" type="car_passenger" depart="38592.00">
        <route edges="e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car1065" type="car_passenger" depart="38610.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car1066" type="car_passenger" depart="38628.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car1067" type="car_passenger" depart="38646.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car1068" type="car_passenger" depart="38664.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car1069" type="car_passenger" depart="38682.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e160 e162"/>
    </vehicle>
    <vehicle id="car1070" type="car_passenger" depart="38700.00">
        <route edges="e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car1071" type="car_passenger" depart="38718.00">
        <route edges="-e361 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1072" type="car_passenger" depart="38736.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1073" type="car_passenger" depart="38754.00">
        <route edges="-e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car1074" type="car_passenger" depart="38772.00">
        <route edges="-e64 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car1075" type="car_passenger" depart="38790.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car1076" type="car_passenger" depart="38808.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car1077" type="car_passenger" depart="38826.00">
        <route edges="e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1078" type="car_passenger" depart="38844.00">
        <route edges="-e294 -e291 e292 -e288 e289 -e221 e222"/>
    </vehicle>
    <vehicle id="car1079" type="car_passenger" depart="38862.00">
        <route edges="-e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car1080" type="car_passenger" depart="38880.00">
        <route edges="e285 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e257"/>
    </vehicle>
    <vehicle id="car1081" type="car_passenger" depart="38898.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300"/>
    </vehicle>
    <vehicle id="car1082" type="car_passenger" depart="38916.00">
        <route edges="-e21 e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1083" type="car_passenger" depart="38934.00">
        <route edges="-e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car1084" type="car_passenger" depart="38952.00">
        <route edges="e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145"/>
    </vehicle>
    <vehicle id="car1085" type="car_passenger" depart="38970.00">
        <route edges="e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car1086" type="car_passenger" depart="38988.00">
        <route edges="-e17 e15 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1087" type="car_passenger" depart="39006.00">
        <route edges="-e244 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1088" type="car_passenger" depart="39024.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191"/>
    </vehicle>
    <vehicle id="car1089" type="car_passenger" depart="39042.00">
        <route edges="e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1090" type="car_passenger" depart="39060.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e35 e125"/>
    </vehicle>
    <vehicle id="car1091" type="car_passenger" depart="39078.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car1092" type="car_passenger" depart="39096.00">
        <route edges="e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car1093" type="car_passenger" depart="39114.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car1094" type="car_passenger" depart="39132.00">
        <route edges="-e18 -e16 e15 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car1095" type="car_passenger" depart="39150.00">
        <route edges="e319 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car1096" type="car_passenger" depart="39168.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car1097" type="car_passenger" depart="39186.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car1098" type="car_passenger" depart="39204.00">
        <route edges="e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car1099" type="car_passenger" depart="39222.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308 e309"/>
    </vehicle>
    <vehicle id="car1100" type="car_passenger" depart="39240.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car1101" type="car_passenger" depart="39258.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car1102" type="car_passenger" depart="39276.00">
        <route edges="e361 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car1103" type="car_passenger" depart="39294.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car1104" type="car_passenger" depart="39312.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e208"/>
    </vehicle>
    <vehicle id="car1105" type="car_passenger" depart="39330.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1106" type="car_passenger" depart="39348.00">
        <route edges="e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car1107" type="car_passenger" depart="39366.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203"/>
    </vehicle>
    <vehicle id="car1108" type="car_passenger" depart="39384.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car1109" type="car_passenger" depart="39402.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54 e56"/>
    </vehicle>
    <vehicle id="car1110" type="car_passenger" depart="39420.00">
        <route edges="-e70 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car1111" type="car_passenger" depart="39438.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car1112" type="car_passenger" depart="39456.00">
        <route edges="-e304 e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car1113" type="car_passenger" depart="39474.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1114" type="car_passenger" depart="39492.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1115" type="car_passenger" depart="39510.00">
        <route edges="e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car1116" type="car_passenger" depart="39528.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1117" type="car_passenger" depart="39546.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car1118" type="car_passenger" depart="39564.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car1119" type="car_passenger" depart="39582.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car1120" type="car_passenger" depart="39600.00">
        <route edges="e38 e108 e109"/>
    </vehicle>
    <vehicle id="car1121" type="car_passenger" depart="39618.00">
        <route edges="e214 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car1122" type="car_passenger" depart="39636.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car1123" type="car_passenger" depart="39654.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car1124" type="car_passenger" depart="39672.00">
        <route edges="e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car1125" type="car_passenger" depart="39690.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car1126" type="car_passenger" depart="39708.00">
        <route edges="e307 e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1127" type="car_passenger" depart="39726.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car1128" type="car_passenger" depart="39744.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1129" type="car_passenger" depart="39762.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car1130" type="car_passenger" depart="39780.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car1131" type="car_passenger" depart="39798.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car1132" type="car_passenger" depart="39816.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car1133" type="car_passenger" depart="39834.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car1134" type="car_passenger" depart="39852.00">
        <route edges="e305 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car1135" type="car_passenger" depart="39870.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car1136" type="car_passenger" depart="39888.00">
        <route edges="e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car1137" type="car_passenger" depart="39906.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car1138" type="car_passenger" depart="39924.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car1139" type="car_passenger" depart="39942.00">
        <route edges="e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car1140" type="car_passenger" depart="39960.00">
        <route edges="e55 -e208"/>
    </vehicle>
    <vehicle id="car1141" type="car_passenger" depart="39978.00">
        <route edges="e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1142" type="car_passenger" depart="39996.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363 e191"/>
    </vehicle>
    <vehicle id="car1143" type="car_passenger" depart="40014.00">
        <route edges="e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car1144" type="car_passenger" depart="40032.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 -e178"/>
    </vehicle>
    <vehicle id="car1145" type="car_passenger" depart="40050.00">
        <route edges="-e172 e173 e170 e358 e352 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car1146" type="car_passenger" depart="40068.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car1147" type="car_passenger" depart="40086.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car1148" type="car_passenger" depart="40104.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car1149" type="car_passenger" depart="40122.00">
        <route edges="-e294 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car1150" type="car_passenger" depart="40140.00">
        <route edges="-e28 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135"/>
    </vehicle>
    <vehicle id="car1151" type="car_passenger" depart="40158.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car1152" type="car_passenger" depart="40176.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car1153" type="car_passenger" depart="40194.00">
        <route edges="e187 e355 e159 e331 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car1154" type="car_passenger" depart="40212.00">
        <route edges="-e208 e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1155" type="car_passenger" depart="40230.00">
        <route edges="e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car1156" type="car_passenger" depart="40248.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e280 e279"/>
    </vehicle>
    <vehicle id="car1157" type="car_passenger" depart="40266.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car1158" type="car_passenger" depart="40284.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car1159" type="car_passenger" depart="40302.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e232"/>
    </vehicle>
    <vehicle id="car1160" type="car_passenger" depart="40320.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car1161" type="car_passenger" depart="40338.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car1162" type="car_passenger" depart="40356.00">
        <route edges="e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1163" type="car_passenger" depart="40374.00">
        <route edges="-e302 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car1164" type="car_passenger" depart="40392.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1165" type="car_passenger" depart="40410.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car1166" type="car_passenger" depart="40428.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10"/>
    </vehicle>
    <vehicle id="car1167" type="car_passenger" depart="40446.00">
        <route edges="-e261 e262 e259"/>
    </vehicle>
    <vehicle id="car1168" type="car_passenger" depart="40464.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car1169" type="car_passenger" depart="40482.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car1170" type="car_passenger" depart="40500.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car1171" type="car_passenger" depart="40518.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car1172" type="car_passenger" depart="40536.00">
        <route edges="-e361 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1173" type="car_passenger" depart="40554.00">
        <route edges="e64 e177 -e169 e168 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car1174" type="car_passenger" depart="40572.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59"/>
    </vehicle>
    <vehicle id="car1175" type="car_passenger" depart="40590.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 e133"/>
    </vehicle>
    <vehicle id="car1176" type="car_passenger" depart="40608.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car1177" type="car_passenger" depart="40626.00">
        <route edges="e297 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car1178" type="car_passenger" depart="40644.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1179" type="car_passenger" depart="40662.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car1180" type="car_passenger" depart="40680.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car1181" type="car_passenger" depart="40698.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1182" type="car_passenger" depart="40716.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218"/>
    </vehicle>
    <vehicle id="car1183" type="car_passenger" depart="40734.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312"/>
    </vehicle>
    <vehicle id="car1184" type="car_passenger" depart="40752.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car1185" type="car_passenger" depart="40770.00">
        <route edges="e120 e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car1186" type="car_passenger" depart="40788.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e349"/>
    </vehicle>
    <vehicle id="car1187" type="car_passenger" depart="40806.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1188" type="car_passenger" depart="40824.00">
        <route edges="e21 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 -e178"/>
    </vehicle>
    <vehicle id="car1189" type="car_passenger" depart="40842.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car1190" type="car_passenger" depart="40860.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car1191" type="car_passenger" depart="40878.00">
        <route edges="e106 -e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car1192" type="car_passenger" depart="40896.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car1193" type="car_passenger" depart="40914.00">
        <route edges="e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car1194" type="car_passenger" depart="40932.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 e244"/>
    </vehicle>
    <vehicle id="car1195" type="car_passenger" depart="40950.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car1196" type="car_passenger" depart="40968.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car1197" type="car_passenger" depart="40986.00">
        <route edges="e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1198" type="car_passenger" depart="41004.00">
        <route edges="e68 e41 e42 e43 e44 e361"/>
    </vehicle>
    <vehicle id="car1199" type="car_passenger" depart="41022.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car1200" type="car_passenger" depart="41040.00">
        <route edges="-e205 e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150"/>
    </vehicle>
    <vehicle id="car1201" type="car_passenger" depart="41058.00">
        <route edges="e63 e67 -e183 e184 -e180 e181 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1202" type="car_passenger" depart="41076.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car1203" type="car_passenger" depart="41094.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1204" type="car_passenger" depart="41112.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194"/>
    </vehicle>
    <vehicle id="car1205" type="car_passenger" depart="41130.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car1206" type="car_passenger" depart="41148.00">
        <route edges="e29 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car1207" type="car_passenger" depart="41166.00">
        <route edges="-e284 -e222 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e269"/>
    </vehicle>
    <vehicle id="car1208" type="car_passenger" depart="41184.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car1209" type="car_passenger" depart="41202.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219"/>
    </vehicle>
    <vehicle id="car1210" type="car_passenger" depart="41220.00">
        <route edges="e76 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car1211" type="car_passenger" depart="41238.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car1212" type="car_passenger" depart="41256.00">
        <route edges="-e264 e265 -e261 e262 e258"/>
    </vehicle>
    <vehicle id="car1213" type="car_passenger" depart="41274.00">
        <route edges="e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car1214" type="car_passenger" depart="41292.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car1215" type="car_passenger" depart="41310.00">
        <route edges="e319 -e191 e192 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car1216" type="car_passenger" depart="41328.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 -e178"/>
    </vehicle>
    <vehicle id="car1217" type="car_passenger" depart="41346.00">
        <route edges="e101 e102 e104"/>
    </vehicle>
    <vehicle id="car1218" type="car_passenger" depart="41364.00">
        <route edges="e186 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car1219" type="car_passenger" depart="41382.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1220" type="car_passenger" depart="41400.00">
        <route edges="e292 -e288 -e287 -e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car1221" type="car_passenger" depart="41418.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e13 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car1222" type="car_passenger" depart="41436.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1223" type="car_passenger" depart="41454.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1224" type="car_passenger" depart="41472.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car1225" type="car_passenger" depart="41490.00">
        <route edges="e214 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car1226" type="car_passenger" depart="41508.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car1227" type="car_passenger" depart="41526.00">
        <route edges="-e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car1228" type="car_passenger" depart="41544.00">
        <route edges="-e4 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car1229" type="car_passenger" depart="41562.00">
        <route edges="e163 e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car1230" type="car_passenger" depart="41580.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car1231" type="car_passenger" depart="41598.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car1232" type="car_passenger" depart="41616.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car1233" type="car_passenger" depart="41634.00">
        <route edges="e259 -e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55"/>
    </vehicle>
    <vehicle id="car1234" type="car_passenger" depart="41652.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60"/>
    </vehicle>
    <vehicle id="car1235" type="car_passenger" depart="41670.00">
        <route edges="e114 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151"/>
    </vehicle>
    <vehicle id="car1236" type="car_passenger" depart="41688.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car1237" type="car_passenger" depart="41706.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151"/>
    </vehicle>
    <vehicle id="car1238" type="car_passenger" depart="41724.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car1239" type="car_passenger" depart="41742.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e167 e178"/>
    </vehicle>
    <vehicle id="car1240" type="car_passenger" depart="41760.00">
        <route edges="e248 -e247 -e244 e245"/>
    </vehicle>
    <vehicle id="car1241" type="car_passenger" depart="41778.00">
        <route edges="e208 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car1242" type="car_passenger" depart="41796.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1243" type="car_passenger" depart="41814.00">
        <route edges="e146 -e70 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 e1"/>
    </vehicle>
    <vehicle id="car1244" type="car_passenger" depart="41832.00">
        <route edges="e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1245" type="car_passenger" depart="41850.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car1246" type="car_passenger" depart="41868.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car1247" type="car_passenger" depart="41886.00">
        <route edges="e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car1248" type="car_passenger" depart="41904.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car1249" type="car_passenger" depart="41922.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69"/>
    </vehicle>
    <vehicle id="car1250" type="car_passenger" depart="41940.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car1251" type="car_passenger" depart="41958.00">
        <route edges="-e244 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car1252" type="car_passenger" depart="41976.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e325"/>
    </vehicle>
    <vehicle id="car1253" type="car_passenger" depart="41994.00">
        <route edges="e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car1254" type="car_passenger" depart="42012.00">
        <route edges="e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145"/>
    </vehicle>
    <vehicle id="car1255" type="car_passenger" depart="42030.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car1256" type="car_passenger" depart="42048.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car1257" type="car_passenger" depart="42066.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car1258" type="car_passenger" depart="42084.00">
        <route edges="-e221 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1259" type="car_passenger" depart="42102.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car1260" type="car_passenger" depart="42120.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55"/>
    </vehicle>
    <vehicle id="car1261" type="car_passenger" depart="42138.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car1262" type="car_passenger" depart="42156.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1263" type="car_passenger" depart="42174.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car1264" type="car_passenger" depart="42192.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1265" type="car_passenger" depart="42210.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car1266" type="car_passenger" depart="42228.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car1267" type="car_passenger" depart="42246.00">
        <route edges="-e304 e306 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car1268" type="car_passenger" depart="42264.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191"/>
    </vehicle>
    <vehicle id="car1269" type="car_passenger" depart="42282.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car1270" type="car_passenger" depart="42300.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1271" type="car_passenger" depart="42318.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car1272" type="car_passenger" depart="42336.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car1273" type="car_passenger" depart="42354.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car1274" type="car_passenger" depart="42372.00">
        <route edges="-e226 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1275" type="car_passenger" depart="42390.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car1276" type="car_passenger" depart="42408.00">
        <route edges="e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1277" type="car_passenger" depart="42426.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car1278" type="car_passenger" depart="42444.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car1279" type="car_passenger" depart="42462.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car1280" type="car_passenger" depart="42480.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car1281" type="car_passenger" depart="42498.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car1282" type="car_passenger" depart="42516.00">
        <route edges="e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car1283" type="car_passenger" depart="42534.00">
        <route edges="e145 -e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car1284" type="car_passenger" depart="42552.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326"/>
    </vehicle>
    <vehicle id="car1285" type="car_passenger" depart="42570.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 -e178 e179"/>
    </vehicle>
    <vehicle id="car1286" type="car_passenger" depart="42588.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1287" type="car_passenger" depart="42606.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car1288" type="car_passenger" depart="42624.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car1289" type="car_passenger" depart="42642.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car1290" type="car_passenger" depart="42660.00">
        <route edges="e307 e215 e148 e57 -e54 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car1291" type="car_passenger" depart="42678.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1292" type="car_passenger" depart="42696.00">
        <route edges="e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1293" type="car_passenger" depart="42714.00">
        <route edges="e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car1294" type="car_passenger" depart="42732.00">
        <route edges="e122 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1295" type="car_passenger" depart="42750.00">
        <route edges="e189 e326 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car1296" type="car_passenger" depart="42768.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1297" type="car_passenger" depart="42786.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car1298" type="car_passenger" depart="42804.00">
        <route edges="-e294 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car1299" type="car_passenger" depart="42822.00">
        <route edges="e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car1300" type="car_passenger" depart="42840.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car1301" type="car_passenger" depart="42858.00">
        <route edges="e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car1302" type="car_passenger" depart="42876.00">
        <route edges="e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car1303" type="car_passenger" depart="42894.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1304" type="car_passenger" depart="42912.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1305" type="car_passenger" depart="42930.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305"/>
    </vehicle>
    <vehicle id="car1306" type="car_passenger" depart="42948.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car1307" type="car_passenger" depart="42966.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car1308" type="car_passenger" depart="42984.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1309" type="car_passenger" depart="43002.00">
        <route edges="e190 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car1310" type="car_passenger" depart="43020.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1311" type="car_passenger" depart="43038.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car1312" type="car_passenger" depart="43056.00">
        <route edges="e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car1313" type="car_passenger" depart="43074.00">
        <route edges="e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car1314" type="car_passenger" depart="43092.00">
        <route edges="e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car1315" type="car_passenger" depart="43110.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car1316" type="car_passenger" depart="43128.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car1317" type="car_passenger" depart="43146.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car1318" type="car_passenger" depart="43164.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car1319" type="car_passenger" depart="43182.00">
        <route edges="e255 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car1320" type="car_passenger" depart="43200.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305 -e254"/>
    </vehicle>
    <vehicle id="car1321" type="car_passenger" depart="43218.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1322" type="car_passenger" depart="43236.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1323" type="car_passenger" depart="43254.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1324" type="car_passenger" depart="43272.00">
        <route edges="e358 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car1325" type="car_passenger" depart="43290.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194"/>
    </vehicle>
    <vehicle id="car1326" type="car_passenger" depart="43308.00">
        <route edges="e14 e19 e366 e26 e124 e27 e175"/>
    </vehicle>
    <vehicle id="car1327" type="car_passenger" depart="43326.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car1328" type="car_passenger" depart="43344.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car1329" type="car_passenger" depart="43362.00">
        <route edges="e172 e174 -e61 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car1330" type="car_passenger" depart="43380.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1331" type="car_passenger" depart="43398.00">
        <route edges="e126 e127 e129 e135 e137 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car1332" type="car_passenger" depart="43416.00">
        <route edges="e254 e316 e255 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car1333" type="car_passenger" depart="43434.00">
        <route edges="e346 -e203 e204 e205 e207 e208"/>
    </vehicle>
    <vehicle id="car1334" type="car_passenger" depart="43452.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car1335" type="car_passenger" depart="43470.00">
        <route edges="e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car1336" type="car_passenger" depart="43488.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308 -e284"/>
    </vehicle>
    <vehicle id="car1337" type="car_passenger" depart="43506.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car1338" type="car_passenger" depart="43524.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car1339" type="car_passenger" depart="43542.00">
        <route edges="e169 e176 -e64 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1340" type="car_passenger" depart="43560.00">
        <route edges="e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1341" type="car_passenger" depart="43578.00">
        <route edges="-e154 -e151 e152 e157 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car1342" type="car_passenger" depart="43596.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1343" type="car_passenger" depart="43614.00">
        <route edges="-e238 e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car1344" type="car_passenger" depart="43632.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e342"/>
    </vehicle>
    <vehicle id="car1345" type="car_passenger" depart="43650.00">
        <route edges="e112 -e109 e110 -e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car1346" type="car_passenger" depart="43668.00">
        <route edges="e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car1347" type="car_passenger" depart="43686.00">
        <route edges="-e183 e184 -e180 e181 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car1348" type="car_passenger" depart="43704.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car1349" type="car_passenger" depart="43722.00">
        <route edges="-e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car1350" type="car_passenger" depart="43740.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 e232"/>
    </vehicle>
    <vehicle id="car1351" type="car_passenger" depart="43758.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car1352" type="car_passenger" depart="43776.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car1353" type="car_passenger" depart="43794.00">
        <route edges="e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car1354" type="car_passenger" depart="43812.00">
        <route edges="-e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car1355" type="car_passenger" depart="43830.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car1356" type="car_passenger" depart="43848.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car1357" type="car_passenger" depart="43866.00">
        <route edges="e187 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car1358" type="car_passenger" depart="43884.00">
        <route edges="-e257 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car1359" type="car_passenger" depart="43902.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car1360" type="car_passenger" depart="43920.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car1361" type="car_passenger" depart="43938.00">
        <route edges="e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car1362" type="car_passenger" depart="43956.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car1363" type="car_passenger" depart="43974.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car1364" type="car_passenger" depart="43992.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car1365" type="car_passenger" depart="44010.00">
        <route edges="e200 e350 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car1366" type="car_passenger" depart="44028.00">
        <route edges="e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1367" type="car_passenger" depart="44046.00">
        <route edges="-e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car1368" type="car_passenger" depart="44064.00">
        <route edges="-e205 e206 e203 e353 e347 e214 e326 e363 e191"/>
    </vehicle>
    <vehicle id="car1369" type="car_passenger" depart="44082.00">
        <route edges="e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car1370" type="car_passenger" depart="44100.00">
        <route edges="e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car1371" type="car_passenger" depart="44118.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1372" type="car_passenger" depart="44136.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car1373" type="car_passenger" depart="44154.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252 e296"/>
    </vehicle>
    <vehicle id="car1374" type="car_passenger" depart="44172.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63"/>
    </vehicle>
    <vehicle id="car1375" type="car_passenger" depart="44190.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1376" type="car_passenger" depart="44208.00">
        <route edges="-e28 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car1377" type="car_passenger" depart="44226.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car1378" type="car_passenger" depart="44244.00">
        <route edges="-e104 -e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144"/>
    </vehicle>
    <vehicle id="car1379" type="car_passenger" depart="44262.00">
        <route edges="-e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1380" type="car_passenger" depart="44280.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315"/>
    </vehicle>
    <vehicle id="car1381" type="car_passenger" depart="44298.00">
        <route edges="e285 e287 e289 e223 e224 e226 e250 e251 -e304 e306 -e283"/>
    </vehicle>
    <vehicle id="car1382" type="car_passenger" depart="44316.00">
        <route edges="e254 e317 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car1383" type="car_passenger" depart="44334.00">
        <route edges="e194 e195 e324 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car1384" type="car_passenger" depart="44352.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car1385" type="car_passenger" depart="44370.00">
        <route edges="e344 e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car1386" type="car_passenger" depart="44388.00">
        <route edges="-e293 -e291 e292 -e288 e289 -e221 e222 e284"/>
    </vehicle>
    <vehicle id="car1387" type="car_passenger" depart="44406.00">
        <route edges="e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car1388" type="car_passenger" depart="44424.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1389" type="car_passenger" depart="44442.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car1390" type="car_passenger" depart="44460.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car1391" type="car_passenger" depart="44478.00">
        <route edges="-e233 -e230 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car1392" type="car_passenger" depart="44496.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10"/>
    </vehicle>
    <vehicle id="car1393" type="car_passenger" depart="44514.00">
        <route edges="e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1394" type="car_passenger" depart="44532.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car1395" type="car_passenger" depart="44550.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car1396" type="car_passenger" depart="44568.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car1397" type="car_passenger" depart="44586.00">
        <route edges="e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car1398" type="car_passenger" depart="44604.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10"/>
    </vehicle>
    <vehicle id="car1399" type="car_passenger" depart="44622.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car1400" type="car_passenger" depart="44640.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e28"/>
    </vehicle>
    <vehicle id="car1401" type="car_passenger" depart="44658.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1402" type="car_passenger" depart="44676.00">
        <route edges="-e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car1403" type="car_passenger" depart="44694.00">
        <route edges="e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car1404" type="car_passenger" depart="44712.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1405" type="car_passenger" depart="44730.00">
        <route edges="e63 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car1406" type="car_passenger" depart="44748.00">
        <route edges="e259 -e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e280"/>
    </vehicle>
    <vehicle id="car1407" type="car_passenger" depart="44766.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1408" type="car_passenger" depart="44784.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car1409" type="car_passenger" depart="44802.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1410" type="car_passenger" depart="44820.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car1411" type="car_passenger" depart="44838.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car1412" type="car_passenger" depart="44856.00">
        <route edges="e362 e46 e48 e49 e51 e52 e54"/>
    </vehicle>
    <vehicle id="car1413" type="car_passenger" depart="44874.00">
        <route edges="e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car1414" type="car_passenger" depart="44892.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1415" type="car_passenger" depart="44910.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55"/>
    </vehicle>
    <vehicle id="car1416" type="car_passenger" depart="44928.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e232"/>
    </vehicle>
    <vehicle id="car1417" type="car_passenger" depart="44946.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1418" type="car_passenger" depart="44964.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car1419" type="car_passenger" depart="44982.00">
        <route edges="-e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33"/>
    </vehicle>
    <vehicle id="car1420" type="car_passenger" depart="45000.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car1421" type="car_passenger" depart="45018.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car1422" type="car_passenger" depart="45036.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1423" type="car_passenger" depart="45054.00">
        <route edges="e26 e124 e28 e100 e20 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car1424" type="car_passenger" depart="45072.00">
        <route edges="-e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car1425" type="car_passenger" depart="45090.00">
        <route edges="e60 e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326"/>
    </vehicle>
    <vehicle id="car1426" type="car_passenger" depart="45108.00">
        <route edges="-e134 e135 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car1427" type="car_passenger" depart="45126.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 e363 e191 e318"/>
    </vehicle>
    <vehicle id="car1428" type="car_passenger" depart="45144.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car1429" type="car_passenger" depart="45162.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1430" type="car_passenger" depart="45180.00">
        <route edges="e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356"/>
    </vehicle>
    <vehicle id="car1431" type="car_passenger" depart="45198.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1432" type="car_passenger" depart="45216.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e20 -e17"/>
    </vehicle>
    <vehicle id="car1433" type="car_passenger" depart="45234.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e64"/>
    </vehicle>
    <vehicle id="car1434" type="car_passenger" depart="45252.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car1435" type="car_passenger" depart="45270.00">
        <route edges="e280 e333 -e283"/>
    </vehicle>
    <vehicle id="car1436" type="car_passenger" depart="45288.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60"/>
    </vehicle>
    <vehicle id="car1437" type="car_passenger" depart="45306.00">
        <route edges="e163 e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car1438" type="car_passenger" depart="45324.00">
        <route edges="e163 e164 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car1439" type="car_passenger" depart="45342.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car1440" type="car_passenger" depart="45360.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car1441" type="car_passenger" depart="45378.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1442" type="car_passenger" depart="45396.00">
        <route edges="e69 e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car1443" type="car_passenger" depart="45414.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car1444" type="car_passenger" depart="45432.00">
        <route edges="e304 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car1445" type="car_passenger" depart="45450.00">
        <route edges="e30 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car1446" type="car_passenger" depart="45468.00">
        <route edges="e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car1447" type="car_passenger" depart="45486.00">
        <route edges="e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1448" type="car_passenger" depart="45504.00">
        <route edges="-e141 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car1449" type="car_passenger" depart="45522.00">
        <route edges="e340 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1450" type="car_passenger" depart="45540.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car1451" type="car_passenger" depart="45558.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car1452" type="car_passenger" depart="45576.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197 e198"/>
    </vehicle>
    <vehicle id="car1453" type="car_passenger" depart="45594.00">
        <route edges="e141 e143 e144 e146"/>
    </vehicle>
    <vehicle id="car1454" type="car_passenger" depart="45612.00">
        <route edges="e115 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car1455" type="car_passenger" depart="45630.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car1456" type="car_passenger" depart="45648.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car1457" type="car_passenger" depart="45666.00">
        <route edges="-e67 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car1458" type="car_passenger" depart="45684.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1459" type="car_passenger" depart="45702.00">
        <route edges="e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car1460" type="car_passenger" depart="45720.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car1461" type="car_passenger" depart="45738.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331"/>
    </vehicle>
    <vehicle id="car1462" type="car_passenger" depart="45756.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1463" type="car_passenger" depart="45774.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1464" type="car_passenger" depart="45792.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car1465" type="car_passenger" depart="45810.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car1466" type="car_passenger" depart="45828.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1467" type="car_passenger" depart="45846.00">
        <route edges="e188 e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car1468" type="car_passenger" depart="45864.00">
        <route edges="-e178 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car1469" type="car_passenger" depart="45882.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car1470" type="car_passenger" depart="45900.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car1471" type="car_passenger" depart="45918.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car1472" type="car_passenger" depart="45936.00">
        <route edges="e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car1473" type="car_passenger" depart="45954.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e269"/>
    </vehicle>
    <vehicle id="car1474" type="car_passenger" depart="45972.00">
        <route edges="-e230 -e229 -e227 e228 -e223 -e221 e222 e284"/>
    </vehicle>
    <vehicle id="car1475" type="car_passenger" depart="45990.00">
        <route edges="e98 -e28 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car1476" type="car_passenger" depart="46008.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car1477" type="car_passenger" depart="46026.00">
        <route edges="e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car1478" type="car_passenger" depart="46044.00">
        <route edges="-e38 e37 e321 e120 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car1479" type="car_passenger" depart="46062.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car1480" type="car_passenger" depart="46080.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car1481" type="car_passenger" depart="46098.00">
        <route edges="e319 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car1482" type="car_passenger" depart="46116.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car1483" type="car_passenger" depart="46134.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car1484" type="car_passenger" depart="46152.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car1485" type="car_passenger" depart="46170.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1486" type="car_passenger" depart="46188.00">
        <route edges="e87 -e4 e3"/>
    </vehicle>
    <vehicle id="car1487" type="car_passenger" depart="46206.00">
        <route edges="e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204 e205 e207 e208"/>
    </vehicle>
    <vehicle id="car1488" type="car_passenger" depart="46224.00">
        <route edges="-e222 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car1489" type="car_passenger" depart="46242.00">
        <route edges="e185 -e172 e173 e170 e358 e352 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car1490" type="car_passenger" depart="46260.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car1491" type="car_passenger" depart="46278.00">
        <route edges="e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146"/>
    </vehicle>
    <vehicle id="car1492" type="car_passenger" depart="46296.00">
        <route edges="e297 -e226 e225 e228 -e223"/>
    </vehicle>
    <vehicle id="car1493" type="car_passenger" depart="46314.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car1494" type="car_passenger" depart="46332.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car1495" type="car_passenger" depart="46350.00">
        <route edges="e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car1496" type="car_passenger" depart="46368.00">
        <route edges="-e291 e292 -e288 -e287 -e285 -e231 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car1497" type="car_passenger" depart="46386.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car1498" type="car_passenger" depart="46404.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1499" type="car_passenger" depart="46422.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car1500" type="car_passenger" depart="46440.00">
        <route edges="e184 -e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car1501" type="car_passenger" depart="46458.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car1502" type="car_passenger" depart="46476.00">
        <route edges="-e232 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car1503" type="car_passenger" depart="46494.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car1504" type="car_passenger" depart="46512.00">
        <route edges="-e219 e220 e256 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car1505" type="car_passenger" depart="46530.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e361"/>
    </vehicle>
    <vehicle id="car1506" type="car_passenger" depart="46548.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1507" type="car_passenger" depart="46566.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60"/>
    </vehicle>
    <vehicle id="car1508" type="car_passenger" depart="46584.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car1509" type="car_passenger" depart="46602.00">
        <route edges="e32 e35 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car1510" type="car_passenger" depart="46620.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car1511" type="car_passenger" depart="46638.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car1512" type="car_passenger" depart="46656.00">
        <route edges="-e361 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22"/>
    </vehicle>
    <vehicle id="car1513" type="car_passenger" depart="46674.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car1514" type="car_passenger" depart="46692.00">
        <route edges="e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1515" type="car_passenger" depart="46710.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 -e203"/>
    </vehicle>
    <vehicle id="car1516" type="car_passenger" depart="46728.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341"/>
    </vehicle>
    <vehicle id="car1517" type="car_passenger" depart="46746.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car1518" type="car_passenger" depart="46764.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142"/>
    </vehicle>
    <vehicle id="car1519" type="car_passenger" depart="46782.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31"/>
    </vehicle>
    <vehicle id="car1520" type="car_passenger" depart="46800.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car1521" type="car_passenger" depart="46818.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car1522" type="car_passenger" depart="46836.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227"/>
    </vehicle>
    <vehicle id="car1523" type="car_passenger" depart="46854.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55"/>
    </vehicle>
    <vehicle id="car1524" type="car_passenger" depart="46872.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car1525" type="car_passenger" depart="46890.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1526" type="car_passenger" depart="46908.00">
        <route edges="e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car1527" type="car_passenger" depart="46926.00">
        <route edges="e202 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car1528" type="car_passenger" depart="46944.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car1529" type="car_passenger" depart="46962.00">
        <route edges="e253 e255 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car1530" type="car_passenger" depart="46980.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 -e300"/>
    </vehicle>
    <vehicle id="car1531" type="car_passenger" depart="46998.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1532" type="car_passenger" depart="47016.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car1533" type="car_passenger" depart="47034.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car1534" type="car_passenger" depart="47052.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1535" type="car_passenger" depart="47070.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car1536" type="car_passenger" depart="47088.00">
        <route edges="-e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car1537" type="car_passenger" depart="47106.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1538" type="car_passenger" depart="47124.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car1539" type="car_passenger" depart="47142.00">
        <route edges="e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1540" type="car_passenger" depart="47160.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1541" type="car_passenger" depart="47178.00">
        <route edges="e340 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1542" type="car_passenger" depart="47196.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1543" type="car_passenger" depart="47214.00">
        <route edges="-e257 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46"/>
    </vehicle>
    <vehicle id="car1544" type="car_passenger" depart="47232.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63"/>
    </vehicle>
    <vehicle id="car1545" type="car_passenger" depart="47250.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car1546" type="car_passenger" depart="47268.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e322"/>
    </vehicle>
    <vehicle id="car1547" type="car_passenger" depart="47286.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159"/>
    </vehicle>
    <vehicle id="car1548" type="car_passenger" depart="47304.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224"/>
    </vehicle>
    <vehicle id="car1549" type="car_passenger" depart="47322.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151"/>
    </vehicle>
    <vehicle id="car1550" type="car_passenger" depart="47340.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car1551" type="car_passenger" depart="47358.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52"/>
    </vehicle>
    <vehicle id="car1552" type="car_passenger" depart="47376.00">
        <route edges="e307 e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car1553" type="car_passenger" depart="47394.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car1554" type="car_passenger" depart="47412.00">
        <route edges="e26 e124 e27 e175 e30 e74"/>
    </vehicle>
    <vehicle id="car1555" type="car_passenger" depart="47430.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car1556" type="car_passenger" depart="47448.00">
        <route edges="e102 -e33 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car1557" type="car_passenger" depart="47466.00">
        <route edges="e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car1558" type="car_passenger" depart="47484.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 e133"/>
    </vehicle>
    <vehicle id="car1559" type="car_passenger" depart="47502.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car1560" type="car_passenger" depart="47520.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car1561" type="car_passenger" depart="47538.00">
        <route edges="e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car1562" type="car_passenger" depart="47556.00">
        <route edges="e102 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1563" type="car_passenger" depart="47574.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63"/>
    </vehicle>
    <vehicle id="car1564" type="car_passenger" depart="47592.00">
        <route edges="e186 e356 e180 e182 e183 -e67 e66 e69 e71 e116 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car1565" type="car_passenger" depart="47610.00">
        <route edges="e167 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car1566" type="car_passenger" depart="47628.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car1567" type="car_passenger" depart="47646.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car1568" type="car_passenger" depart="47664.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car1569" type="car_passenger" depart="47682.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car1570" type="car_passenger" depart="47700.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1571" type="car_passenger" depart="47718.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car1572" type="car_passenger" depart="47736.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car1573" type="car_passenger" depart="47754.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227"/>
    </vehicle>
    <vehicle id="car1574" type="car_passenger" depart="47772.00">
        <route edges="e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1575" type="car_passenger" depart="47790.00">
        <route edges="-e296 e297 e250 e251 e315 e253 e255 -e219 e220 e256 e364"/>
    </vehicle>
    <vehicle id="car1576" type="car_passenger" depart="47808.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car1577" type="car_passenger" depart="47826.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car1578" type="car_passenger" depart="47844.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car1579" type="car_passenger" depart="47862.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1580" type="car_passenger" depart="47880.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e280 e279"/>
    </vehicle>
    <vehicle id="car1581" type="car_passenger" depart="47898.00">
        <route edges="e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1582" type="car_passenger" depart="47916.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car1583" type="car_passenger" depart="47934.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car1584" type="car_passenger" depart="47952.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364"/>
    </vehicle>
    <vehicle id="car1585" type="car_passenger" depart="47970.00">
        <route edges="e174 -e61 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car1586" type="car_passenger" depart="47988.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car1587" type="car_passenger" depart="48006.00">
        <route edges="-e221 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car1588" type="car_passenger" depart="48024.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1589" type="car_passenger" depart="48042.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car1590" type="car_passenger" depart="48060.00">
        <route edges="e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car1591" type="car_passenger" depart="48078.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car1592" type="car_passenger" depart="48096.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car1593" type="car_passenger" depart="48114.00">
        <route edges="e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car1594" type="car_passenger" depart="48132.00">
        <route edges="e128 e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car1595" type="car_passenger" depart="48150.00">
        <route edges="e337 e332 e187 e356 e180 e182 e183 -e67 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car1596" type="car_passenger" depart="48168.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car1597" type="car_passenger" depart="48186.00">
        <route edges="e192 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car1598" type="car_passenger" depart="48204.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car1599" type="car_passenger" depart="48222.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car1600" type="car_passenger" depart="48240.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car1601" type="car_passenger" depart="48258.00">
        <route edges="e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1602" type="car_passenger" depart="48276.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car1603" type="car_passenger" depart="48294.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1604" type="car_passenger" depart="48312.00">
        <route edges="e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car1605" type="car_passenger" depart="48330.00">
        <route edges="e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364"/>
    </vehicle>
    <vehicle id="car1606" type="car_passenger" depart="48348.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car1607" type="car_passenger" depart="48366.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car1608" type="car_passenger" depart="48384.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car1609" type="car_passenger" depart="48402.00">
        <route edges="e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car1610" type="car_passenger" depart="48420.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1611" type="car_passenger" depart="48438.00">
        <route edges="e344 e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 e133"/>
    </vehicle>
    <vehicle id="car1612" type="car_passenger" depart="48456.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car1613" type="car_passenger" depart="48474.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car1614" type="car_passenger" depart="48492.00">
        <route edges="-e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car1615" type="car_passenger" depart="48510.00">
        <route edges="e144 e146 -e70 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car1616" type="car_passenger" depart="48528.00">
        <route edges="e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347"/>
    </vehicle>
    <vehicle id="car1617" type="car_passenger" depart="48546.00">
        <route edges="e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car1618" type="car_passenger" depart="48564.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car1619" type="car_passenger" depart="48582.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car1620" type="car_passenger" depart="48600.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241"/>
    </vehicle>
    <vehicle id="car1621" type="car_passenger" depart="48618.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1622" type="car_passenger" depart="48636.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car1623" type="car_passenger" depart="48654.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car1624" type="car_passenger" depart="48672.00">
        <route edges="e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205"/>
    </vehicle>
    <vehicle id="car1625" type="car_passenger" depart="48690.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2"/>
    </vehicle>
    <vehicle id="car1626" type="car_passenger" depart="48708.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car1627" type="car_passenger" depart="48726.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299"/>
    </vehicle>
    <vehicle id="car1628" type="car_passenger" depart="48744.00">
        <route edges="-e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car1629" type="car_passenger" depart="48762.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1630" type="car_passenger" depart="48780.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car1631" type="car_passenger" depart="48798.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car1632" type="car_passenger" depart="48816.00">
        <route edges="e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1633" type="car_passenger" depart="48834.00">
        <route edges="e158 e355 e159 e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car1634" type="car_passenger" depart="48852.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e345 e202 -e200 e201 -e197 e198"/>
    </vehicle>
    <vehicle id="car1635" type="car_passenger" depart="48870.00">
        <route edges="e210 e216 e353 e347 e214 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car1636" type="car_passenger" depart="48888.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1637" type="car_passenger" depart="48906.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car1638" type="car_passenger" depart="48924.00">
        <route edges="e76 e157 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car1639" type="car_passenger" depart="48942.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1640" type="car_passenger" depart="48960.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11"/>
    </vehicle>
    <vehicle id="car1641" type="car_passenger" depart="48978.00">
        <route edges="e34 e36 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car1642" type="car_passenger" depart="48996.00">
        <route edges="e132 -e134 e135 e137 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car1643" type="car_passenger" depart="49014.00">
        <route edges="e112 -e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car1644" type="car_passenger" depart="49032.00">
        <route edges="e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356"/>
    </vehicle>
    <vehicle id="car1645" type="car_passenger" depart="49050.00">
        <route edges="e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1646" type="car_passenger" depart="49068.00">
        <route edges="e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car1647" type="car_passenger" depart="49086.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car1648" type="car_passenger" depart="49104.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car1649" type="car_passenger" depart="49122.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254 e316"/>
    </vehicle>
    <vehicle id="car1650" type="car_passenger" depart="49140.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car1651" type="car_passenger" depart="49158.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365 e330"/>
    </vehicle>
    <vehicle id="car1652" type="car_passenger" depart="49176.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car1653" type="car_passenger" depart="49194.00">
        <route edges="e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car1654" type="car_passenger" depart="49212.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car1655" type="car_passenger" depart="49230.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1656" type="car_passenger" depart="49248.00">
        <route edges="e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car1657" type="car_passenger" depart="49266.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car1658" type="car_passenger" depart="49284.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car1659" type="car_passenger" depart="49302.00">
        <route edges="e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car1660" type="car_passenger" depart="49320.00">
        <route edges="e95 -e12 e11 e14 e20"/>
    </vehicle>
    <vehicle id="car1661" type="car_passenger" depart="49338.00">
        <route edges="e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car1662" type="car_passenger" depart="49356.00">
        <route edges="e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car1663" type="car_passenger" depart="49374.00">
        <route edges="e250 e251 -e304 e306 -e281"/>
    </vehicle>
    <vehicle id="car1664" type="car_passenger" depart="49392.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car1665" type="car_passenger" depart="49410.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car1666" type="car_passenger" depart="49428.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car1667" type="car_passenger" depart="49446.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356"/>
    </vehicle>
    <vehicle id="car1668" type="car_passenger" depart="49464.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1669" type="car_passenger" depart="49482.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144"/>
    </vehicle>
    <vehicle id="car1670" type="car_passenger" depart="49500.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59"/>
    </vehicle>
    <vehicle id="car1671" type="car_passenger" depart="49518.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car1672" type="car_passenger" depart="49536.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car1673" type="car_passenger" depart="49554.00">
        <route edges="e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car1674" type="car_passenger" depart="49572.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car1675" type="car_passenger" depart="49590.00">
        <route edges="-e230 -e229 -e227 e228"/>
    </vehicle>
    <vehicle id="car1676" type="car_passenger" depart="49608.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car1677" type="car_passenger" depart="49626.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 -e203"/>
    </vehicle>
    <vehicle id="car1678" type="car_passenger" depart="49644.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car1679" type="car_passenger" depart="49662.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43"/>
    </vehicle>
    <vehicle id="car1680" type="car_passenger" depart="49680.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350"/>
    </vehicle>
    <vehicle id="car1681" type="car_passenger" depart="49698.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car1682" type="car_passenger" depart="49716.00">
        <route edges="e275 e276 e348 -e270 e271"/>
    </vehicle>
    <vehicle id="car1683" type="car_passenger" depart="49734.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car1684" type="car_passenger" depart="49752.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car1685" type="car_passenger" depart="49770.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car1686" type="car_passenger" depart="49788.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car1687" type="car_passenger" depart="49806.00">
        <route edges="e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car1688" type="car_passenger" depart="49824.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car1689" type="car_passenger" depart="49842.00">
        <route edges="-e304 e306 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car1690" type="car_passenger" depart="49860.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e322"/>
    </vehicle>
    <vehicle id="car1691" type="car_passenger" depart="49878.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 e244 e246"/>
    </vehicle>
    <vehicle id="car1692" type="car_passenger" depart="49896.00">
        <route edges="e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153"/>
    </vehicle>
    <vehicle id="car1693" type="car_passenger" depart="49914.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347"/>
    </vehicle>
    <vehicle id="car1694" type="car_passenger" depart="49932.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car1695" type="car_passenger" depart="49950.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1696" type="car_passenger" depart="49968.00">
        <route edges="e159 e331 e336"/>
    </vehicle>
    <vehicle id="car1697" type="car_passenger" depart="49986.00">
        <route edges="e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car1698" type="car_passenger" depart="50004.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car1699" type="car_passenger" depart="50022.00">
        <route edges="e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car1700" type="car_passenger" depart="50040.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car1701" type="car_passenger" depart="50058.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car1702" type="car_passenger" depart="50076.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car1703" type="car_passenger" depart="50094.00">
        <route edges="e303 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car1704" type="car_passenger" depart="50112.00">
        <route edges="-e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car1705" type="car_passenger" depart="50130.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car1706" type="car_passenger" depart="50148.00">
        <route edges="e251 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car1707" type="car_passenger" depart="50166.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car1708" type="car_passenger" depart="50184.00">
        <route edges="e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car1709" type="car_passenger" depart="50202.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car1710" type="car_passenger" depart="50220.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1711" type="car_passenger" depart="50238.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car1712" type="car_passenger" depart="50256.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car1713" type="car_passenger" depart="50274.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car1714" type="car_passenger" depart="50292.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1715" type="car_passenger" depart="50310.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car1716" type="car_passenger" depart="50328.00">
        <route edges="-e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1717" type="car_passenger" depart="50346.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car1718" type="car_passenger" depart="50364.00">
        <route edges="-e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car1719" type="car_passenger" depart="50382.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car1720" type="car_passenger" depart="50400.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1721" type="car_passenger" depart="50418.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1722" type="car_passenger" depart="50436.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1723" type="car_passenger" depart="50454.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car1724" type="car_passenger" depart="50472.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car1725" type="car_passenger" depart="50490.00">
        <route edges="e338 e163 e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car1726" type="car_passenger" depart="50508.00">
        <route edges="e112 -e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car1727" type="car_passenger" depart="50526.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e365"/>
    </vehicle>
    <vehicle id="car1728" type="car_passenger" depart="50544.00">
        <route edges="e164 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car1729" type="car_passenger" depart="50562.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car1730" type="car_passenger" depart="50580.00">
        <route edges="e106 -e104 -e102 -e101 -e97 -e12 e11 e14 e19 e365"/>
    </vehicle>
    <vehicle id="car1731" type="car_passenger" depart="50598.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116"/>
    </vehicle>
    <vehicle id="car1732" type="car_passenger" depart="50616.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e116"/>
    </vehicle>
    <vehicle id="car1733" type="car_passenger" depart="50634.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366"/>
    </vehicle>
    <vehicle id="car1734" type="car_passenger" depart="50652.00">
        <route edges="e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1735" type="car_passenger" depart="50670.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343"/>
    </vehicle>
    <vehicle id="car1736" type="car_passenger" depart="50688.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car1737" type="car_passenger" depart="50706.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54"/>
    </vehicle>
    <vehicle id="car1738" type="car_passenger" depart="50724.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car1739" type="car_passenger" depart="50742.00">
        <route edges="e182 e183 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car1740" type="car_passenger" depart="50760.00">
        <route edges="e203 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car1741" type="car_passenger" depart="50778.00">
        <route edges="e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e342 e167"/>
    </vehicle>
    <vehicle id="car1742" type="car_passenger" depart="50796.00">
        <route edges="e192 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car1743" type="car_passenger" depart="50814.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car1744" type="car_passenger" depart="50832.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1745" type="car_passenger" depart="50850.00">
        <route edges="e188 e190 e364 e217 e219 e334 e254"/>
    </vehicle>
    <vehicle id="car1746" type="car_passenger" depart="50868.00">
        <route edges="-e189 e188 e190 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car1747" type="car_passenger" depart="50886.00">
        <route edges="-e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320"/>
    </vehicle>
    <vehicle id="car1748" type="car_passenger" depart="50904.00">
        <route edges="e23 e366 e26 e124 e27 e175"/>
    </vehicle>
    <vehicle id="car1749" type="car_passenger" depart="50922.00">
        <route edges="e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car1750" type="car_passenger" depart="50940.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e64"/>
    </vehicle>
    <vehicle id="car1751" type="car_passenger" depart="50958.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car1752" type="car_passenger" depart="50976.00">
        <route edges="e309 e221"/>
    </vehicle>
    <vehicle id="car1753" type="car_passenger" depart="50994.00">
        <route edges="-e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337"/>
    </vehicle>
    <vehicle id="car1754" type="car_passenger" depart="51012.00">
        <route edges="e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1755" type="car_passenger" depart="51030.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car1756" type="car_passenger" depart="51048.00">
        <route edges="e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1757" type="car_passenger" depart="51066.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car1758" type="car_passenger" depart="51084.00">
        <route edges="e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1759" type="car_passenger" depart="51102.00">
        <route edges="-e294 -e291 e292 -e288 -e287 -e285"/>
    </vehicle>
    <vehicle id="car1760" type="car_passenger" depart="51120.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car1761" type="car_passenger" depart="51138.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car1762" type="car_passenger" depart="51156.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1763" type="car_passenger" depart="51174.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car1764" type="car_passenger" depart="51192.00">
        <route edges="e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1765" type="car_passenger" depart="51210.00">
        <route edges="e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252 e296"/>
    </vehicle>
    <vehicle id="car1766" type="car_passenger" depart="51228.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car1767" type="car_passenger" depart="51246.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car1768" type="car_passenger" depart="51264.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119 e71"/>
    </vehicle>
    <vehicle id="car1769" type="car_passenger" depart="51282.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car1770" type="car_passenger" depart="51300.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car1771" type="car_passenger" depart="51318.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60"/>
    </vehicle>
    <vehicle id="car1772" type="car_passenger" depart="51336.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e187"/>
    </vehicle>
    <vehicle id="car1773" type="car_passenger" depart="51354.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car1774" type="car_passenger" depart="51372.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car1775" type="car_passenger" depart="51390.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car1776" type="car_passenger" depart="51408.00">
        <route edges="e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car1777" type="car_passenger" depart="51426.00">
        <route edges="e121 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car1778" type="car_passenger" depart="51444.00">
        <route edges="-e132 e133 e138 e140"/>
    </vehicle>
    <vehicle id="car1779" type="car_passenger" depart="51462.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1780" type="car_passenger" depart="51480.00">
        <route edges="e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1781" type="car_passenger" depart="51498.00">
        <route edges="e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car1782" type="car_passenger" depart="51516.00">
        <route edges="e115 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e67 e339"/>
    </vehicle>
    <vehicle id="car1783" type="car_passenger" depart="51534.00">
        <route edges="-e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e38"/>
    </vehicle>
    <vehicle id="car1784" type="car_passenger" depart="51552.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1785" type="car_passenger" depart="51570.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car1786" type="car_passenger" depart="51588.00">
        <route edges="-e178 e179 e342 e166 e336 e169 e176 -e64 e63 e66"/>
    </vehicle>
    <vehicle id="car1787" type="car_passenger" depart="51606.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car1788" type="car_passenger" depart="51624.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car1789" type="car_passenger" depart="51642.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car1790" type="car_passenger" depart="51660.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car1791" type="car_passenger" depart="51678.00">
        <route edges="e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car1792" type="car_passenger" depart="51696.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191"/>
    </vehicle>
    <vehicle id="car1793" type="car_passenger" depart="51714.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car1794" type="car_passenger" depart="51732.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65"/>
    </vehicle>
    <vehicle id="car1795" type="car_passenger" depart="51750.00">
        <route edges="e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43"/>
    </vehicle>
    <vehicle id="car1796" type="car_passenger" depart="51768.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1797" type="car_passenger" depart="51786.00">
        <route edges="e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car1798" type="car_passenger" depart="51804.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car1799" type="car_passenger" depart="51822.00">
        <route edges="e117 e39 e118 e41 e42 e43 e45 e60 e63 e67 e339"/>
    </vehicle>
    <vehicle id="car1800" type="car_passenger" depart="51840.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car1801" type="car_passenger" depart="51858.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e365 e329"/>
    </vehicle>
    <vehicle id="car1802" type="car_passenger" depart="51876.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119 e71"/>
    </vehicle>
    <vehicle id="car1803" type="car_passenger" depart="51894.00">
        <route edges="e202 e350 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car1804" type="car_passenger" depart="51912.00">
        <route edges="-e178 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car1805" type="car_passenger" depart="51930.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car1806" type="car_passenger" depart="51948.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car1807" type="car_passenger" depart="51966.00">
        <route edges="e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1808" type="car_passenger" depart="51984.00">
        <route edges="e303 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car1809" type="car_passenger" depart="52002.00">
        <route edges="e179 e342 e166 e337 e332 e187"/>
    </vehicle>
    <vehicle id="car1810" type="car_passenger" depart="52020.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1811" type="car_passenger" depart="52038.00">
        <route edges="e26 e124 e27"/>
    </vehicle>
    <vehicle id="car1812" type="car_passenger" depart="52056.00">
        <route edges="e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car1813" type="car_passenger" depart="52074.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car1814" type="car_passenger" depart="52092.00">
        <route edges="e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car1815" type="car_passenger" depart="52110.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e322"/>
    </vehicle>
    <vehicle id="car1816" type="car_passenger" depart="52128.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1817" type="car_passenger" depart="52146.00">
        <route edges="e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car1818" type="car_passenger" depart="52164.00">
        <route edges="e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312"/>
    </vehicle>
    <vehicle id="car1819" type="car_passenger" depart="52182.00">
        <route edges="e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car1820" type="car_passenger" depart="52200.00">
        <route edges="e206 e203 e353 e347 e214 -e189 e188"/>
    </vehicle>
    <vehicle id="car1821" type="car_passenger" depart="52218.00">
        <route edges="-e227 e228 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car1822" type="car_passenger" depart="52236.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1823" type="car_passenger" depart="52254.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car1824" type="car_passenger" depart="52272.00">
        <route edges="e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car1825" type="car_passenger" depart="52290.00">
        <route edges="e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car1826" type="car_passenger" depart="52308.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car1827" type="car_passenger" depart="52326.00">
        <route edges="e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car1828" type="car_passenger" depart="52344.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car1829" type="car_passenger" depart="52362.00">
        <route edges="-e136 e137 -e154 -e151 e152 e157 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car1830" type="car_passenger" depart="52380.00">
        <route edges="e183 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218"/>
    </vehicle>
    <vehicle id="car1831" type="car_passenger" depart="52398.00">
        <route edges="-e54 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car1832" type="car_passenger" depart="52416.00">
        <route edges="-e64 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car1833" type="car_passenger" depart="52434.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e336"/>
    </vehicle>
    <vehicle id="car1834" type="car_passenger" depart="52452.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e20 e80"/>
    </vehicle>
    <vehicle id="car1835" type="car_passenger" depart="52470.00">
        <route edges="e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car1836" type="car_passenger" depart="52488.00">
        <route edges="e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car1837" type="car_passenger" depart="52506.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car1838" type="car_passenger" depart="52524.00">
        <route edges="-e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car1839" type="car_passenger" depart="52542.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car1840" type="car_passenger" depart="52560.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142"/>
    </vehicle>
    <vehicle id="car1841" type="car_passenger" depart="52578.00">
        <route edges="e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1842" type="car_passenger" depart="52596.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car1843" type="car_passenger" depart="52614.00">
        <route edges="-e294 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car1844" type="car_passenger" depart="52632.00">
        <route edges="e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car1845" type="car_passenger" depart="52650.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car1846" type="car_passenger" depart="52668.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car1847" type="car_passenger" depart="52686.00">
        <route edges="-e91 e92 e90 e328 e7 e9 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car1848" type="car_passenger" depart="52704.00">
        <route edges="e126 e127 e129 e135 e137 -e154"/>
    </vehicle>
    <vehicle id="car1849" type="car_passenger" depart="52722.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222 -e282"/>
    </vehicle>
    <vehicle id="car1850" type="car_passenger" depart="52740.00">
        <route edges="-e104 -e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car1851" type="car_passenger" depart="52758.00">
        <route edges="e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1852" type="car_passenger" depart="52776.00">
        <route edges="e62 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 e322"/>
    </vehicle>
    <vehicle id="car1853" type="car_passenger" depart="52794.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car1854" type="car_passenger" depart="52812.00">
        <route edges="e344 e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car1855" type="car_passenger" depart="52830.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car1856" type="car_passenger" depart="52848.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59"/>
    </vehicle>
    <vehicle id="car1857" type="car_passenger" depart="52866.00">
        <route edges="-e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car1858" type="car_passenger" depart="52884.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car1859" type="car_passenger" depart="52902.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car1860" type="car_passenger" depart="52920.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e13 e81 -e15"/>
    </vehicle>
    <vehicle id="car1861" type="car_passenger" depart="52938.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36"/>
    </vehicle>
    <vehicle id="car1862" type="car_passenger" depart="52956.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1863" type="car_passenger" depart="52974.00">
        <route edges="e182 e183 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car1864" type="car_passenger" depart="52992.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car1865" type="car_passenger" depart="53010.00">
        <route edges="e287 e289 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1866" type="car_passenger" depart="53028.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car1867" type="car_passenger" depart="53046.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 -e101"/>
    </vehicle>
    <vehicle id="car1868" type="car_passenger" depart="53064.00">
        <route edges="e164 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car1869" type="car_passenger" depart="53082.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car1870" type="car_passenger" depart="53100.00">
        <route edges="e189 e325 e213 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car1871" type="car_passenger" depart="53118.00">
        <route edges="e126 e127 e129 e135 e136"/>
    </vehicle>
    <vehicle id="car1872" type="car_passenger" depart="53136.00">
        <route edges="e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22"/>
    </vehicle>
    <vehicle id="car1873" type="car_passenger" depart="53154.00">
        <route edges="e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car1874" type="car_passenger" depart="53172.00">
        <route edges="-e279 e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car1875" type="car_passenger" depart="53190.00">
        <route edges="-e169 e168 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1876" type="car_passenger" depart="53208.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car1877" type="car_passenger" depart="53226.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car1878" type="car_passenger" depart="53244.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car1879" type="car_passenger" depart="53262.00">
        <route edges="-e279 e280 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1880" type="car_passenger" depart="53280.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car1881" type="car_passenger" depart="53298.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car1882" type="car_passenger" depart="53316.00">
        <route edges="e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car1883" type="car_passenger" depart="53334.00">
        <route edges="-e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1884" type="car_passenger" depart="53352.00">
        <route edges="e363 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car1885" type="car_passenger" depart="53370.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car1886" type="car_passenger" depart="53388.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 e133"/>
    </vehicle>
    <vehicle id="car1887" type="car_passenger" depart="53406.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1888" type="car_passenger" depart="53424.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car1889" type="car_passenger" depart="53442.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car1890" type="car_passenger" depart="53460.00">
        <route edges="-e257 e256 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e232"/>
    </vehicle>
    <vehicle id="car1891" type="car_passenger" depart="53478.00">
        <route edges="e157 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car1892" type="car_passenger" depart="53496.00">
        <route edges="e106 -e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car1893" type="car_passenger" depart="53514.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car1894" type="car_passenger" depart="53532.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151"/>
    </vehicle>
    <vehicle id="car1895" type="car_passenger" depart="53550.00">
        <route edges="e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car1896" type="car_passenger" depart="53568.00">
        <route edges="e93 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car1897" type="car_passenger" depart="53586.00">
        <route edges="e140 e142 e150 e158 e355 e159 e331 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car1898" type="car_passenger" depart="53604.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car1899" type="car_passenger" depart="53622.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343"/>
    </vehicle>
    <vehicle id="car1900" type="car_passenger" depart="53640.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car1901" type="car_passenger" depart="53658.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78"/>
    </vehicle>
    <vehicle id="car1902" type="car_passenger" depart="53676.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car1903" type="car_passenger" depart="53694.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car1904" type="car_passenger" depart="53712.00">
        <route edges="e254 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e208"/>
    </vehicle>
    <vehicle id="car1905" type="car_passenger" depart="53730.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car1906" type="car_passenger" depart="53748.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car1907" type="car_passenger" depart="53766.00">
        <route edges="e162 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 -e21"/>
    </vehicle>
    <vehicle id="car1908" type="car_passenger" depart="53784.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e39"/>
    </vehicle>
    <vehicle id="car1909" type="car_passenger" depart="53802.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car1910" type="car_passenger" depart="53820.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car1911" type="car_passenger" depart="53838.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car1912" type="car_passenger" depart="53856.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car1913" type="car_passenger" depart="53874.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car1914" type="car_passenger" depart="53892.00">
        <route edges="e184 -e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car1915" type="car_passenger" depart="53910.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car1916" type="car_passenger" depart="53928.00">
        <route edges="-e91 e92 e90 e328 e7 e9 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car1917" type="car_passenger" depart="53946.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car1918" type="car_passenger" depart="53964.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car1919" type="car_passenger" depart="53982.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car1920" type="car_passenger" depart="54000.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1921" type="car_passenger" depart="54018.00">
        <route edges="e284 e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1922" type="car_passenger" depart="54036.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car1923" type="car_passenger" depart="54054.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car1924" type="car_passenger" depart="54072.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car1925" type="car_passenger" depart="54090.00">
        <route edges="e163 e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car1926" type="car_passenger" depart="54108.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car1927" type="car_passenger" depart="54126.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car1928" type="car_passenger" depart="54144.00">
        <route edges="-e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car1929" type="car_passenger" depart="54162.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44"/>
    </vehicle>
    <vehicle id="car1930" type="car_passenger" depart="54180.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car1931" type="car_passenger" depart="54198.00">
        <route edges="e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car1932" type="car_passenger" depart="54216.00">
        <route edges="e330 e26 e124 e27 e175 e29 e31 e32 e35 e125"/>
    </vehicle>
    <vehicle id="car1933" type="car_passenger" depart="54234.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car1934" type="car_passenger" depart="54252.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car1935" type="car_passenger" depart="54270.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1936" type="car_passenger" depart="54288.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154"/>
    </vehicle>
    <vehicle id="car1937" type="car_passenger" depart="54306.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car1938" type="car_passenger" depart="54324.00">
        <route edges="e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car1939" type="car_passenger" depart="54342.00">
        <route edges="-e109 e110 -e38 e37"/>
    </vehicle>
    <vehicle id="car1940" type="car_passenger" depart="54360.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233"/>
    </vehicle>
    <vehicle id="car1941" type="car_passenger" depart="54378.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e13 e81"/>
    </vehicle>
    <vehicle id="car1942" type="car_passenger" depart="54396.00">
        <route edges="e232 e234 e235"/>
    </vehicle>
    <vehicle id="car1943" type="car_passenger" depart="54414.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car1944" type="car_passenger" depart="54432.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car1945" type="car_passenger" depart="54450.00">
        <route edges="e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car1946" type="car_passenger" depart="54468.00">
        <route edges="e192 e325 e213 e346 e354 -e210 -e55 e54 e56"/>
    </vehicle>
    <vehicle id="car1947" type="car_passenger" depart="54486.00">
        <route edges="e347 e214 e326 e363 e191 -e193 e194"/>
    </vehicle>
    <vehicle id="car1948" type="car_passenger" depart="54504.00">
        <route edges="-e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car1949" type="car_passenger" depart="54522.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car1950" type="car_passenger" depart="54540.00">
        <route edges="e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car1951" type="car_passenger" depart="54558.00">
        <route edges="e166 e336 e169 e176 -e64 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1952" type="car_passenger" depart="54576.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car1953" type="car_passenger" depart="54594.00">
        <route edges="e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car1954" type="car_passenger" depart="54612.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e347"/>
    </vehicle>
    <vehicle id="car1955" type="car_passenger" depart="54630.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1956" type="car_passenger" depart="54648.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175"/>
    </vehicle>
    <vehicle id="car1957" type="car_passenger" depart="54666.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176 -e64 e63"/>
    </vehicle>
    <vehicle id="car1958" type="car_passenger" depart="54684.00">
        <route edges="e309 e222 -e282 e283 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car1959" type="car_passenger" depart="54702.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car1960" type="car_passenger" depart="54720.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car1961" type="car_passenger" depart="54738.00">
        <route edges="-e279 e280 e333 -e317"/>
    </vehicle>
    <vehicle id="car1962" type="car_passenger" depart="54756.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car1963" type="car_passenger" depart="54774.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254"/>
    </vehicle>
    <vehicle id="car1964" type="car_passenger" depart="54792.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car1965" type="car_passenger" depart="54810.00">
        <route edges="e98 e100 e20 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car1966" type="car_passenger" depart="54828.00">
        <route edges="e106 -e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car1967" type="car_passenger" depart="54846.00">
        <route edges="-e101 -e97 -e12 e11 e14 e20 e80"/>
    </vehicle>
    <vehicle id="car1968" type="car_passenger" depart="54864.00">
        <route edges="e140 e142 e150 e158 e355 e159 e331 e336 e168 e351 -e170 e171"/>
    </vehicle>
    <vehicle id="car1969" type="car_passenger" depart="54882.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car1970" type="car_passenger" depart="54900.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e28 e100"/>
    </vehicle>
    <vehicle id="car1971" type="car_passenger" depart="54918.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236"/>
    </vehicle>
    <vehicle id="car1972" type="car_passenger" depart="54936.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car1973" type="car_passenger" depart="54954.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 -e178"/>
    </vehicle>
    <vehicle id="car1974" type="car_passenger" depart="54972.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car1975" type="car_passenger" depart="54990.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car1976" type="car_passenger" depart="55008.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car1977" type="car_passenger" depart="55026.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253"/>
    </vehicle>
    <vehicle id="car1978" type="car_passenger" depart="55044.00">
        <route edges="e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car1979" type="car_passenger" depart="55062.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car1980" type="car_passenger" depart="55080.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car1981" type="car_passenger" depart="55098.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car1982" type="car_passenger" depart="55116.00">
        <route edges="-e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car1983" type="car_passenger" depart="55134.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e218"/>
    </vehicle>
    <vehicle id="car1984" type="car_passenger" depart="55152.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car1985" type="car_passenger" depart="55170.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335"/>
    </vehicle>
    <vehicle id="car1986" type="car_passenger" depart="55188.00">
        <route edges="e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car1987" type="car_passenger" depart="55206.00">
        <route edges="e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car1988" type="car_passenger" depart="55224.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car1989" type="car_passenger" depart="55242.00">
        <route edges="e156 -e153 e154 -e137 e136 e138"/>
    </vehicle>
    <vehicle id="car1990" type="car_passenger" depart="55260.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69"/>
    </vehicle>
    <vehicle id="car1991" type="car_passenger" depart="55278.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car1992" type="car_passenger" depart="55296.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car1993" type="car_passenger" depart="55314.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car1994" type="car_passenger" depart="55332.00">
        <route edges="-e21 e22 e98 -e28 e27 e175 e30 e74 e75"/>
    </vehicle>
    <vehicle id="car1995" type="car_passenger" depart="55350.00">
        <route edges="e315 e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car1996" type="car_passenger" depart="55368.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car1997" type="car_passenger" depart="55386.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car1998" type="car_passenger" depart="55404.00">
        <route edges="e358 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car1999" type="car_passenger" depart="55422.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 -e101"/>
    </vehicle>
    <vehicle id="car2000" type="car_passenger" depart="55440.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car2001" type="car_passenger" depart="55458.00">
        <route edges="e33 -e102 -e101 -e97 -e12 e11 e13 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2002" type="car_passenger" depart="55476.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car2003" type="car_passenger" depart="55494.00">
        <route edges="-e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car2004" type="car_passenger" depart="55512.00">
        <route edges="e204 e205 e207"/>
    </vehicle>
    <vehicle id="car2005" type="car_passenger" depart="55530.00">
        <route edges="-e361 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 e139 -e154 -e151"/>
    </vehicle>
    <vehicle id="car2006" type="car_passenger" depart="55548.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car2007" type="car_passenger" depart="55566.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car2008" type="car_passenger" depart="55584.00">
        <route edges="e154 -e137 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car2009" type="car_passenger" depart="55602.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2010" type="car_passenger" depart="55620.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car2011" type="car_passenger" depart="55638.00">
        <route edges="e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338"/>
    </vehicle>
    <vehicle id="car2012" type="car_passenger" depart="55656.00">
        <route edges="-e183 e184 -e180 e181 e159 e331 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car2013" type="car_passenger" depart="55674.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car2014" type="car_passenger" depart="55692.00">
        <route edges="-e246 -e244 -e242 -e240 e241"/>
    </vehicle>
    <vehicle id="car2015" type="car_passenger" depart="55710.00">
        <route edges="e297 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153"/>
    </vehicle>
    <vehicle id="car2016" type="car_passenger" depart="55728.00">
        <route edges="e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car2017" type="car_passenger" depart="55746.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car2018" type="car_passenger" depart="55764.00">
        <route edges="e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21"/>
    </vehicle>
    <vehicle id="car2019" type="car_passenger" depart="55782.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116"/>
    </vehicle>
    <vehicle id="car2020" type="car_passenger" depart="55800.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car2021" type="car_passenger" depart="55818.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 e100"/>
    </vehicle>
    <vehicle id="car2022" type="car_passenger" depart="55836.00">
        <route edges="-e191 e192 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car2023" type="car_passenger" depart="55854.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 e259"/>
    </vehicle>
    <vehicle id="car2024" type="car_passenger" depart="55872.00">
        <route edges="e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car2025" type="car_passenger" depart="55890.00">
        <route edges="e168 e352 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car2026" type="car_passenger" depart="55908.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car2027" type="car_passenger" depart="55926.00">
        <route edges="-e197 e198 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car2028" type="car_passenger" depart="55944.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car2029" type="car_passenger" depart="55962.00">
        <route edges="e363 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2030" type="car_passenger" depart="55980.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car2031" type="car_passenger" depart="55998.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car2032" type="car_passenger" depart="56016.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car2033" type="car_passenger" depart="56034.00">
        <route edges="-e141 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350"/>
    </vehicle>
    <vehicle id="car2034" type="car_passenger" depart="56052.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car2035" type="car_passenger" depart="56070.00">
        <route edges="-e141 e142 e150 e158 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car2036" type="car_passenger" depart="56088.00">
        <route edges="-e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2037" type="car_passenger" depart="56106.00">
        <route edges="e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car2038" type="car_passenger" depart="56124.00">
        <route edges="e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car2039" type="car_passenger" depart="56142.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car2040" type="car_passenger" depart="56160.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car2041" type="car_passenger" depart="56178.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car2042" type="car_passenger" depart="56196.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car2043" type="car_passenger" depart="56214.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2044" type="car_passenger" depart="56232.00">
        <route edges="e348 -e270 e271 e277 e267"/>
    </vehicle>
    <vehicle id="car2045" type="car_passenger" depart="56250.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car2046" type="car_passenger" depart="56268.00">
        <route edges="e257 -e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car2047" type="car_passenger" depart="56286.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car2048" type="car_passenger" depart="56304.00">
        <route edges="e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car2049" type="car_passenger" depart="56322.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car2050" type="car_passenger" depart="56340.00">
        <route edges="-e230 -e229 -e227"/>
    </vehicle>
    <vehicle id="car2051" type="car_passenger" depart="56358.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58"/>
    </vehicle>
    <vehicle id="car2052" type="car_passenger" depart="56376.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e366 e26"/>
    </vehicle>
    <vehicle id="car2053" type="car_passenger" depart="56394.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car2054" type="car_passenger" depart="56412.00">
        <route edges="e210 e216 -e203"/>
    </vehicle>
    <vehicle id="car2055" type="car_passenger" depart="56430.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car2056" type="car_passenger" depart="56448.00">
        <route edges="e356 e180 e182 e183 -e67 e66 e70"/>
    </vehicle>
    <vehicle id="car2057" type="car_passenger" depart="56466.00">
        <route edges="e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e99"/>
    </vehicle>
    <vehicle id="car2058" type="car_passenger" depart="56484.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46"/>
    </vehicle>
    <vehicle id="car2059" type="car_passenger" depart="56502.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car2060" type="car_passenger" depart="56520.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2061" type="car_passenger" depart="56538.00">
        <route edges="e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252 e296"/>
    </vehicle>
    <vehicle id="car2062" type="car_passenger" depart="56556.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2063" type="car_passenger" depart="56574.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e347"/>
    </vehicle>
    <vehicle id="car2064" type="car_passenger" depart="56592.00">
        <route edges="e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e121"/>
    </vehicle>
    <vehicle id="car2065" type="car_passenger" depart="56610.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 e231 e285 e287 e289"/>
    </vehicle>
    <vehicle id="car2066" type="car_passenger" depart="56628.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car2067" type="car_passenger" depart="56646.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car2068" type="car_passenger" depart="56664.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192"/>
    </vehicle>
    <vehicle id="car2069" type="car_passenger" depart="56682.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car2070" type="car_passenger" depart="56700.00">
        <route edges="-e64 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car2071" type="car_passenger" depart="56718.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321 e120"/>
    </vehicle>
    <vehicle id="car2072" type="car_passenger" depart="56736.00">
        <route edges="e21 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2073" type="car_passenger" depart="56754.00">
        <route edges="e110 -e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car2074" type="car_passenger" depart="56772.00">
        <route edges="e31 e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2075" type="car_passenger" depart="56790.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car2076" type="car_passenger" depart="56808.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car2077" type="car_passenger" depart="56826.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car2078" type="car_passenger" depart="56844.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car2079" type="car_passenger" depart="56862.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44"/>
    </vehicle>
    <vehicle id="car2080" type="car_passenger" depart="56880.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e220"/>
    </vehicle>
    <vehicle id="car2081" type="car_passenger" depart="56898.00">
        <route edges="e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42"/>
    </vehicle>
    <vehicle id="car2082" type="car_passenger" depart="56916.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car2083" type="car_passenger" depart="56934.00">
        <route edges="e28 e100 e20 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car2084" type="car_passenger" depart="56952.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e347"/>
    </vehicle>
    <vehicle id="car2085" type="car_passenger" depart="56970.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car2086" type="car_passenger" depart="56988.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car2087" type="car_passenger" depart="57006.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337"/>
    </vehicle>
    <vehicle id="car2088" type="car_passenger" depart="57024.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car2089" type="car_passenger" depart="57042.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2090" type="car_passenger" depart="57060.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car2091" type="car_passenger" depart="57078.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 e244"/>
    </vehicle>
    <vehicle id="car2092" type="car_passenger" depart="57096.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car2093" type="car_passenger" depart="57114.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2094" type="car_passenger" depart="57132.00">
        <route edges="e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car2095" type="car_passenger" depart="57150.00">
        <route edges="e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car2096" type="car_passenger" depart="57168.00">
        <route edges="-e257 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115"/>
    </vehicle>
    <vehicle id="car2097" type="car_passenger" depart="57186.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car2098" type="car_passenger" depart="57204.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car2099" type="car_passenger" depart="57222.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car2100" type="car_passenger" depart="57240.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car2101" type="car_passenger" depart="57258.00">
        <route edges="e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car2102" type="car_passenger" depart="57276.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car2103" type="car_passenger" depart="57294.00">
        <route edges="e34 e36 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car2104" type="car_passenger" depart="57312.00">
        <route edges="e267 e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car2105" type="car_passenger" depart="57330.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2106" type="car_passenger" depart="57348.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203"/>
    </vehicle>
    <vehicle id="car2107" type="car_passenger" depart="57366.00">
        <route edges="e365 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2108" type="car_passenger" depart="57384.00">
        <route edges="-e279 e280 -e219 e220 e256 e363 e192"/>
    </vehicle>
    <vehicle id="car2109" type="car_passenger" depart="57402.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2110" type="car_passenger" depart="57420.00">
        <route edges="e145 -e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2111" type="car_passenger" depart="57438.00">
        <route edges="e177 -e169 e168 e352 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203"/>
    </vehicle>
    <vehicle id="car2112" type="car_passenger" depart="57456.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car2113" type="car_passenger" depart="57474.00">
        <route edges="e364 e218"/>
    </vehicle>
    <vehicle id="car2114" type="car_passenger" depart="57492.00">
        <route edges="e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2115" type="car_passenger" depart="57510.00">
        <route edges="e296 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car2116" type="car_passenger" depart="57528.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e167"/>
    </vehicle>
    <vehicle id="car2117" type="car_passenger" depart="57546.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car2118" type="car_passenger" depart="57564.00">
        <route edges="-e18 -e16 e15 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2119" type="car_passenger" depart="57582.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car2120" type="car_passenger" depart="57600.00">
        <route edges="e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2121" type="car_passenger" depart="57618.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car2122" type="car_passenger" depart="57636.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car2123" type="car_passenger" depart="57654.00">
        <route edges="e138 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car2124" type="car_passenger" depart="57672.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car2125" type="car_passenger" depart="57690.00">
        <route edges="e297 e250 e251 -e304 e306 -e283"/>
    </vehicle>
    <vehicle id="car2126" type="car_passenger" depart="57708.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e32"/>
    </vehicle>
    <vehicle id="car2127" type="car_passenger" depart="57726.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car2128" type="car_passenger" depart="57744.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228"/>
    </vehicle>
    <vehicle id="car2129" type="car_passenger" depart="57762.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49"/>
    </vehicle>
    <vehicle id="car2130" type="car_passenger" depart="57780.00">
        <route edges="e23 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car2131" type="car_passenger" depart="57798.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car2132" type="car_passenger" depart="57816.00">
        <route edges="e180 e182 e183 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car2133" type="car_passenger" depart="57834.00">
        <route edges="e248 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car2134" type="car_passenger" depart="57852.00">
        <route edges="e126 e127 e129 e135 e137 -e154"/>
    </vehicle>
    <vehicle id="car2135" type="car_passenger" depart="57870.00">
        <route edges="-e246 -e244 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car2136" type="car_passenger" depart="57888.00">
        <route edges="e213 e346 e354"/>
    </vehicle>
    <vehicle id="car2137" type="car_passenger" depart="57906.00">
        <route edges="e222 -e282 e283 -e317 -e254"/>
    </vehicle>
    <vehicle id="car2138" type="car_passenger" depart="57924.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car2139" type="car_passenger" depart="57942.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144"/>
    </vehicle>
    <vehicle id="car2140" type="car_passenger" depart="57960.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e325 e213"/>
    </vehicle>
    <vehicle id="car2141" type="car_passenger" depart="57978.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22"/>
    </vehicle>
    <vehicle id="car2142" type="car_passenger" depart="57996.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car2143" type="car_passenger" depart="58014.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e286"/>
    </vehicle>
    <vehicle id="car2144" type="car_passenger" depart="58032.00">
        <route edges="e66 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2145" type="car_passenger" depart="58050.00">
        <route edges="e296 e300 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car2146" type="car_passenger" depart="58068.00">
        <route edges="e193 -e191 e192 e325 e213 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car2147" type="car_passenger" depart="58086.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2148" type="car_passenger" depart="58104.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2149" type="car_passenger" depart="58122.00">
        <route edges="e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2150" type="car_passenger" depart="58140.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car2151" type="car_passenger" depart="58158.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car2152" type="car_passenger" depart="58176.00">
        <route edges="e227 e229 e231"/>
    </vehicle>
    <vehicle id="car2153" type="car_passenger" depart="58194.00">
        <route edges="e118 e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343"/>
    </vehicle>
    <vehicle id="car2154" type="car_passenger" depart="58212.00">
        <route edges="-e299 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2155" type="car_passenger" depart="58230.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car2156" type="car_passenger" depart="58248.00">
        <route edges="e358 e352 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car2157" type="car_passenger" depart="58266.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213"/>
    </vehicle>
    <vehicle id="car2158" type="car_passenger" depart="58284.00">
        <route edges="e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car2159" type="car_passenger" depart="58302.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e35 e125 e72"/>
    </vehicle>
    <vehicle id="car2160" type="car_passenger" depart="58320.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car2161" type="car_passenger" depart="58338.00">
        <route edges="e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2162" type="car_passenger" depart="58356.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2163" type="car_passenger" depart="58374.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car2164" type="car_passenger" depart="58392.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car2165" type="car_passenger" depart="58410.00">
        <route edges="-e169 e168 e352 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car2166" type="car_passenger" depart="58428.00">
        <route edges="e285 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 -e101"/>
    </vehicle>
    <vehicle id="car2167" type="car_passenger" depart="58446.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car2168" type="car_passenger" depart="58464.00">
        <route edges="e162 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car2169" type="car_passenger" depart="58482.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168"/>
    </vehicle>
    <vehicle id="car2170" type="car_passenger" depart="58500.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car2171" type="car_passenger" depart="58518.00">
        <route edges="e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car2172" type="car_passenger" depart="58536.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car2173" type="car_passenger" depart="58554.00">
        <route edges="e317 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car2174" type="car_passenger" depart="58572.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2175" type="car_passenger" depart="58590.00">
        <route edges="e316 e255 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car2176" type="car_passenger" depart="58608.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253"/>
    </vehicle>
    <vehicle id="car2177" type="car_passenger" depart="58626.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2178" type="car_passenger" depart="58644.00">
        <route edges="e281 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2179" type="car_passenger" depart="58662.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car2180" type="car_passenger" depart="58680.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car2181" type="car_passenger" depart="58698.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2182" type="car_passenger" depart="58716.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car2183" type="car_passenger" depart="58734.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car2184" type="car_passenger" depart="58752.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car2185" type="car_passenger" depart="58770.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2186" type="car_passenger" depart="58788.00">
        <route edges="e337 e332 e187 e357 -e150 e149"/>
    </vehicle>
    <vehicle id="car2187" type="car_passenger" depart="58806.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car2188" type="car_passenger" depart="58824.00">
        <route edges="e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car2189" type="car_passenger" depart="58842.00">
        <route edges="-e226 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car2190" type="car_passenger" depart="58860.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car2191" type="car_passenger" depart="58878.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car2192" type="car_passenger" depart="58896.00">
        <route edges="-e189 e188 e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2193" type="car_passenger" depart="58914.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car2194" type="car_passenger" depart="58932.00">
        <route edges="-e317 -e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car2195" type="car_passenger" depart="58950.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car2196" type="car_passenger" depart="58968.00">
        <route edges="e189 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2197" type="car_passenger" depart="58986.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2198" type="car_passenger" depart="59004.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172"/>
    </vehicle>
    <vehicle id="car2199" type="car_passenger" depart="59022.00">
        <route edges="-e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car2200" type="car_passenger" depart="59040.00">
        <route edges="e305 e316 e255 -e219 e220 e256 e363 e191"/>
    </vehicle>
    <vehicle id="car2201" type="car_passenger" depart="59058.00">
        <route edges="e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2202" type="car_passenger" depart="59076.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car2203" type="car_passenger" depart="59094.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car2204" type="car_passenger" depart="59112.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car2205" type="car_passenger" depart="59130.00">
        <route edges="e110 -e38 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car2206" type="car_passenger" depart="59148.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73"/>
    </vehicle>
    <vehicle id="car2207" type="car_passenger" depart="59166.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e281"/>
    </vehicle>
    <vehicle id="car2208" type="car_passenger" depart="59184.00">
        <route edges="e165 e197"/>
    </vehicle>
    <vehicle id="car2209" type="car_passenger" depart="59202.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2210" type="car_passenger" depart="59220.00">
        <route edges="e139 -e154 -e151 e152 e157 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car2211" type="car_passenger" depart="59238.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car2212" type="car_passenger" depart="59256.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2213" type="car_passenger" depart="59274.00">
        <route edges="e182 e183"/>
    </vehicle>
    <vehicle id="car2214" type="car_passenger" depart="59292.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2215" type="car_passenger" depart="59310.00">
        <route edges="-e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car2216" type="car_passenger" depart="59328.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e317"/>
    </vehicle>
    <vehicle id="car2217" type="car_passenger" depart="59346.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2218" type="car_passenger" depart="59364.00">
        <route edges="e106 -e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car2219" type="car_passenger" depart="59382.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car2220" type="car_passenger" depart="59400.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car2221" type="car_passenger" depart="59418.00">
        <route edges="e284 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car2222" type="car_passenger" depart="59436.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236"/>
    </vehicle>
    <vehicle id="car2223" type="car_passenger" depart="59454.00">
        <route edges="-e101 -e97 -e12 e11 e13 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2224" type="car_passenger" depart="59472.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car2225" type="car_passenger" depart="59490.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car2226" type="car_passenger" depart="59508.00">
        <route edges="e29 e31 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car2227" type="car_passenger" depart="59526.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e33"/>
    </vehicle>
    <vehicle id="car2228" type="car_passenger" depart="59544.00">
        <route edges="e267 e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car2229" type="car_passenger" depart="59562.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car2230" type="car_passenger" depart="59580.00">
        <route edges="-e238 e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car2231" type="car_passenger" depart="59598.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366 e26"/>
    </vehicle>
    <vehicle id="car2232" type="car_passenger" depart="59616.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2233" type="car_passenger" depart="59634.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car2234" type="car_passenger" depart="59652.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54 e56"/>
    </vehicle>
    <vehicle id="car2235" type="car_passenger" depart="59670.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car2236" type="car_passenger" depart="59688.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car2237" type="car_passenger" depart="59706.00">
        <route edges="-e180 e181 e159 e332 e186"/>
    </vehicle>
    <vehicle id="car2238" type="car_passenger" depart="59724.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car2239" type="car_passenger" depart="59742.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car2240" type="car_passenger" depart="59760.00">
        <route edges="-e172 e173 e170 e358 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car2241" type="car_passenger" depart="59778.00">
        <route edges="-e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car2242" type="car_passenger" depart="59796.00">
        <route edges="e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car2243" type="car_passenger" depart="59814.00">
        <route edges="-e12 e11 e14 e19"/>
    </vehicle>
    <vehicle id="car2244" type="car_passenger" depart="59832.00">
        <route edges="-e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236"/>
    </vehicle>
    <vehicle id="car2245" type="car_passenger" depart="59850.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car2246" type="car_passenger" depart="59868.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car2247" type="car_passenger" depart="59886.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e365"/>
    </vehicle>
    <vehicle id="car2248" type="car_passenger" depart="59904.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car2249" type="car_passenger" depart="59922.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car2250" type="car_passenger" depart="59940.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car2251" type="car_passenger" depart="59958.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2252" type="car_passenger" depart="59976.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car2253" type="car_passenger" depart="59994.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2254" type="car_passenger" depart="60012.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car2255" type="car_passenger" depart="60030.00">
        <route edges="e78 e123 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2256" type="car_passenger" depart="60048.00">
        <route edges="e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car2257" type="car_passenger" depart="60066.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79"/>
    </vehicle>
    <vehicle id="car2258" type="car_passenger" depart="60084.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car2259" type="car_passenger" depart="60102.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car2260" type="car_passenger" depart="60120.00">
        <route edges="e305 e316 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car2261" type="car_passenger" depart="60138.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153"/>
    </vehicle>
    <vehicle id="car2262" type="car_passenger" depart="60156.00">
        <route edges="-e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car2263" type="car_passenger" depart="60174.00">
        <route edges="e202 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2264" type="car_passenger" depart="60192.00">
        <route edges="e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car2265" type="car_passenger" depart="60210.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 -e203"/>
    </vehicle>
    <vehicle id="car2266" type="car_passenger" depart="60228.00">
        <route edges="-e93 e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154"/>
    </vehicle>
    <vehicle id="car2267" type="car_passenger" depart="60246.00">
        <route edges="e319 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e167 e178"/>
    </vehicle>
    <vehicle id="car2268" type="car_passenger" depart="60264.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60"/>
    </vehicle>
    <vehicle id="car2269" type="car_passenger" depart="60282.00">
        <route edges="e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2270" type="car_passenger" depart="60300.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car2271" type="car_passenger" depart="60318.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226"/>
    </vehicle>
    <vehicle id="car2272" type="car_passenger" depart="60336.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338"/>
    </vehicle>
    <vehicle id="car2273" type="car_passenger" depart="60354.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car2274" type="car_passenger" depart="60372.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79"/>
    </vehicle>
    <vehicle id="car2275" type="car_passenger" depart="60390.00">
        <route edges="e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car2276" type="car_passenger" depart="60408.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car2277" type="car_passenger" depart="60426.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car2278" type="car_passenger" depart="60444.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car2279" type="car_passenger" depart="60462.00">
        <route edges="e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car2280" type="car_passenger" depart="60480.00">
        <route edges="e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car2281" type="car_passenger" depart="60498.00">
        <route edges="e21 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2282" type="car_passenger" depart="60516.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337"/>
    </vehicle>
    <vehicle id="car2283" type="car_passenger" depart="60534.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146"/>
    </vehicle>
    <vehicle id="car2284" type="car_passenger" depart="60552.00">
        <route edges="e183 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car2285" type="car_passenger" depart="60570.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2286" type="car_passenger" depart="60588.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2287" type="car_passenger" depart="60606.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144"/>
    </vehicle>
    <vehicle id="car2288" type="car_passenger" depart="60624.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e35 e125"/>
    </vehicle>
    <vehicle id="car2289" type="car_passenger" depart="60642.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252 e296"/>
    </vehicle>
    <vehicle id="car2290" type="car_passenger" depart="60660.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car2291" type="car_passenger" depart="60678.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car2292" type="car_passenger" depart="60696.00">
        <route edges="e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car2293" type="car_passenger" depart="60714.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car2294" type="car_passenger" depart="60732.00">
        <route edges="e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car2295" type="car_passenger" depart="60750.00">
        <route edges="e36 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154"/>
    </vehicle>
    <vehicle id="car2296" type="car_passenger" depart="60768.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car2297" type="car_passenger" depart="60786.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2298" type="car_passenger" depart="60804.00">
        <route edges="e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175 e29"/>
    </vehicle>
    <vehicle id="car2299" type="car_passenger" depart="60822.00">
        <route edges="e159 -e178"/>
    </vehicle>
    <vehicle id="car2300" type="car_passenger" depart="60840.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car2301" type="car_passenger" depart="60858.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car2302" type="car_passenger" depart="60876.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car2303" type="car_passenger" depart="60894.00">
        <route edges="e183 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car2304" type="car_passenger" depart="60912.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2305" type="car_passenger" depart="60930.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car2306" type="car_passenger" depart="60948.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351 -e170 e171 e172 e174"/>
    </vehicle>
    <vehicle id="car2307" type="car_passenger" depart="60966.00">
        <route edges="e112 -e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car2308" type="car_passenger" depart="60984.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e13 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2309" type="car_passenger" depart="61002.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187"/>
    </vehicle>
    <vehicle id="car2310" type="car_passenger" depart="61020.00">
        <route edges="-e257 e256 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car2311" type="car_passenger" depart="61038.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2312" type="car_passenger" depart="61056.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car2313" type="car_passenger" depart="61074.00">
        <route edges="e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car2314" type="car_passenger" depart="61092.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car2315" type="car_passenger" depart="61110.00">
        <route edges="e317 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car2316" type="car_passenger" depart="61128.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car2317" type="car_passenger" depart="61146.00">
        <route edges="-e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car2318" type="car_passenger" depart="61164.00">
        <route edges="e259 -e243 -e240 e241 e311 e313 e235"/>
    </vehicle>
    <vehicle id="car2319" type="car_passenger" depart="61182.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car2320" type="car_passenger" depart="61200.00">
        <route edges="-e180 e181 e159 e331 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car2321" type="car_passenger" depart="61218.00">
        <route edges="-e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car2322" type="car_passenger" depart="61236.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car2323" type="car_passenger" depart="61254.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car2324" type="car_passenger" depart="61272.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2325" type="car_passenger" depart="61290.00">
        <route edges="e114 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2326" type="car_passenger" depart="61308.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car2327" type="car_passenger" depart="61326.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car2328" type="car_passenger" depart="61344.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2329" type="car_passenger" depart="61362.00">
        <route edges="-e285 e285"/>
    </vehicle>
    <vehicle id="car2330" type="car_passenger" depart="61380.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car2331" type="car_passenger" depart="61398.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car2332" type="car_passenger" depart="61416.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car2333" type="car_passenger" depart="61434.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car2334" type="car_passenger" depart="61452.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2335" type="car_passenger" depart="61470.00">
        <route edges="e60 e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car2336" type="car_passenger" depart="61488.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car2337" type="car_passenger" depart="61506.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120"/>
    </vehicle>
    <vehicle id="car2338" type="car_passenger" depart="61524.00">
        <route edges="e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car2339" type="car_passenger" depart="61542.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car2340" type="car_passenger" depart="61560.00">
        <route edges="e64 e177 -e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car2341" type="car_passenger" depart="61578.00">
        <route edges="e183 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 -e284"/>
    </vehicle>
    <vehicle id="car2342" type="car_passenger" depart="61596.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e212"/>
    </vehicle>
    <vehicle id="car2343" type="car_passenger" depart="61614.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2344" type="car_passenger" depart="61632.00">
        <route edges="e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341"/>
    </vehicle>
    <vehicle id="car2345" type="car_passenger" depart="61650.00">
        <route edges="e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car2346" type="car_passenger" depart="61668.00">
        <route edges="e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car2347" type="car_passenger" depart="61686.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e281 e282"/>
    </vehicle>
    <vehicle id="car2348" type="car_passenger" depart="61704.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e280"/>
    </vehicle>
    <vehicle id="car2349" type="car_passenger" depart="61722.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306"/>
    </vehicle>
    <vehicle id="car2350" type="car_passenger" depart="61740.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car2351" type="car_passenger" depart="61758.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e167 e178"/>
    </vehicle>
    <vehicle id="car2352" type="car_passenger" depart="61776.00">
        <route edges="e319 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car2353" type="car_passenger" depart="61794.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31"/>
    </vehicle>
    <vehicle id="car2354" type="car_passenger" depart="61812.00">
        <route edges="e307 e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car2355" type="car_passenger" depart="61830.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car2356" type="car_passenger" depart="61848.00">
        <route edges="e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car2357" type="car_passenger" depart="61866.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car2358" type="car_passenger" depart="61884.00">
        <route edges="e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2359" type="car_passenger" depart="61902.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car2360" type="car_passenger" depart="61920.00">
        <route edges="e29 e31 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car2361" type="car_passenger" depart="61938.00">
        <route edges="-e61 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car2362" type="car_passenger" depart="61956.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2363" type="car_passenger" depart="61974.00">
        <route edges="e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165"/>
    </vehicle>
    <vehicle id="car2364" type="car_passenger" depart="61992.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2365" type="car_passenger" depart="62010.00">
        <route edges="e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347"/>
    </vehicle>
    <vehicle id="car2366" type="car_passenger" depart="62028.00">
        <route edges="e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car2367" type="car_passenger" depart="62046.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192"/>
    </vehicle>
    <vehicle id="car2368" type="car_passenger" depart="62064.00">
        <route edges="-e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car2369" type="car_passenger" depart="62082.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2370" type="car_passenger" depart="62100.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e119 e71"/>
    </vehicle>
    <vehicle id="car2371" type="car_passenger" depart="62118.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203"/>
    </vehicle>
    <vehicle id="car2372" type="car_passenger" depart="62136.00">
        <route edges="-e132 e133 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40"/>
    </vehicle>
    <vehicle id="car2373" type="car_passenger" depart="62154.00">
        <route edges="e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2374" type="car_passenger" depart="62172.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76"/>
    </vehicle>
    <vehicle id="car2375" type="car_passenger" depart="62190.00">
        <route edges="e256 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car2376" type="car_passenger" depart="62208.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car2377" type="car_passenger" depart="62226.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car2378" type="car_passenger" depart="62244.00">
        <route edges="e110 -e38 e37 e321 e120 e125 e73 e31 e33"/>
    </vehicle>
    <vehicle id="car2379" type="car_passenger" depart="62262.00">
        <route edges="e66 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2380" type="car_passenger" depart="62280.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2381" type="car_passenger" depart="62298.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car2382" type="car_passenger" depart="62316.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345"/>
    </vehicle>
    <vehicle id="car2383" type="car_passenger" depart="62334.00">
        <route edges="e283 -e333 -e280"/>
    </vehicle>
    <vehicle id="car2384" type="car_passenger" depart="62352.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car2385" type="car_passenger" depart="62370.00">
        <route edges="e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car2386" type="car_passenger" depart="62388.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car2387" type="car_passenger" depart="62406.00">
        <route edges="e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car2388" type="car_passenger" depart="62424.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59"/>
    </vehicle>
    <vehicle id="car2389" type="car_passenger" depart="62442.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321 e120"/>
    </vehicle>
    <vehicle id="car2390" type="car_passenger" depart="62460.00">
        <route edges="-e296 e297 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car2391" type="car_passenger" depart="62478.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car2392" type="car_passenger" depart="62496.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car2393" type="car_passenger" depart="62514.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189"/>
    </vehicle>
    <vehicle id="car2394" type="car_passenger" depart="62532.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car2395" type="car_passenger" depart="62550.00">
        <route edges="e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180"/>
    </vehicle>
    <vehicle id="car2396" type="car_passenger" depart="62568.00">
        <route edges="-e180 e181 e159 e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54 e56"/>
    </vehicle>
    <vehicle id="car2397" type="car_passenger" depart="62586.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car2398" type="car_passenger" depart="62604.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car2399" type="car_passenger" depart="62622.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e181"/>
    </vehicle>
    <vehicle id="car2400" type="car_passenger" depart="62640.00">
        <route edges="e189 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car2401" type="car_passenger" depart="62658.00">
        <route edges="e312 -e233 -e230 -e229 -e227"/>
    </vehicle>
    <vehicle id="car2402" type="car_passenger" depart="62676.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car2403" type="car_passenger" depart="62694.00">
        <route edges="e170 e358 e352 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car2404" type="car_passenger" depart="62712.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189"/>
    </vehicle>
    <vehicle id="car2405" type="car_passenger" depart="62730.00">
        <route edges="e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2406" type="car_passenger" depart="62748.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car2407" type="car_passenger" depart="62766.00">
        <route edges="-e151 e152 e157 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car2408" type="car_passenger" depart="62784.00">
        <route edges="e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car2409" type="car_passenger" depart="62802.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car2410" type="car_passenger" depart="62820.00">
        <route edges="e187 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e325 e212"/>
    </vehicle>
    <vehicle id="car2411" type="car_passenger" depart="62838.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2412" type="car_passenger" depart="62856.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36"/>
    </vehicle>
    <vehicle id="car2413" type="car_passenger" depart="62874.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car2414" type="car_passenger" depart="62892.00">
        <route edges="e214 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e361"/>
    </vehicle>
    <vehicle id="car2415" type="car_passenger" depart="62910.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car2416" type="car_passenger" depart="62928.00">
        <route edges="e22 e98 e100"/>
    </vehicle>
    <vehicle id="car2417" type="car_passenger" depart="62946.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car2418" type="car_passenger" depart="62964.00">
        <route edges="e303 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car2419" type="car_passenger" depart="62982.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car2420" type="car_passenger" depart="63000.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26"/>
    </vehicle>
    <vehicle id="car2421" type="car_passenger" depart="63018.00">
        <route edges="e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car2422" type="car_passenger" depart="63036.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228"/>
    </vehicle>
    <vehicle id="car2423" type="car_passenger" depart="63054.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116"/>
    </vehicle>
    <vehicle id="car2424" type="car_passenger" depart="63072.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car2425" type="car_passenger" depart="63090.00">
        <route edges="e7 e8 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car2426" type="car_passenger" depart="63108.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car2427" type="car_passenger" depart="63126.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car2428" type="car_passenger" depart="63144.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car2429" type="car_passenger" depart="63162.00">
        <route edges="-e302 -e301 -e298 e300 -e304 e306"/>
    </vehicle>
    <vehicle id="car2430" type="car_passenger" depart="63180.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e317"/>
    </vehicle>
    <vehicle id="car2431" type="car_passenger" depart="63198.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car2432" type="car_passenger" depart="63216.00">
        <route edges="e284 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car2433" type="car_passenger" depart="63234.00">
        <route edges="-e54 e55 -e208"/>
    </vehicle>
    <vehicle id="car2434" type="car_passenger" depart="63252.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366"/>
    </vehicle>
    <vehicle id="car2435" type="car_passenger" depart="63270.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142"/>
    </vehicle>
    <vehicle id="car2436" type="car_passenger" depart="63288.00">
        <route edges="e73 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car2437" type="car_passenger" depart="63306.00">
        <route edges="e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car2438" type="car_passenger" depart="63324.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153"/>
    </vehicle>
    <vehicle id="car2439" type="car_passenger" depart="63342.00">
        <route edges="e62 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car2440" type="car_passenger" depart="63360.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car2441" type="car_passenger" depart="63378.00">
        <route edges="e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2442" type="car_passenger" depart="63396.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245"/>
    </vehicle>
    <vehicle id="car2443" type="car_passenger" depart="63414.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38"/>
    </vehicle>
    <vehicle id="car2444" type="car_passenger" depart="63432.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car2445" type="car_passenger" depart="63450.00">
        <route edges="e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car2446" type="car_passenger" depart="63468.00">
        <route edges="e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car2447" type="car_passenger" depart="63486.00">
        <route edges="-e195 e196 e193 -e191 e192 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car2448" type="car_passenger" depart="63504.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car2449" type="car_passenger" depart="63522.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2450" type="car_passenger" depart="63540.00">
        <route edges="e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341"/>
    </vehicle>
    <vehicle id="car2451" type="car_passenger" depart="63558.00">
        <route edges="e130 e133 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car2452" type="car_passenger" depart="63576.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315"/>
    </vehicle>
    <vehicle id="car2453" type="car_passenger" depart="63594.00">
        <route edges="e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2454" type="car_passenger" depart="63612.00">
        <route edges="e187 e355 e159 e331"/>
    </vehicle>
    <vehicle id="car2455" type="car_passenger" depart="63630.00">
        <route edges="e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2456" type="car_passenger" depart="63648.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 -e178 e179"/>
    </vehicle>
    <vehicle id="car2457" type="car_passenger" depart="63666.00">
        <route edges="e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 -e67"/>
    </vehicle>
    <vehicle id="car2458" type="car_passenger" depart="63684.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40"/>
    </vehicle>
    <vehicle id="car2459" type="car_passenger" depart="63702.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225"/>
    </vehicle>
    <vehicle id="car2460" type="car_passenger" depart="63720.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car2461" type="car_passenger" depart="63738.00">
        <route edges="-e293 -e291 e292 -e288 -e287 -e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car2462" type="car_passenger" depart="63756.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car2463" type="car_passenger" depart="63774.00">
        <route edges="e21 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car2464" type="car_passenger" depart="63792.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 -e21"/>
    </vehicle>
    <vehicle id="car2465" type="car_passenger" depart="63810.00">
        <route edges="-e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2466" type="car_passenger" depart="63828.00">
        <route edges="e317 -e333 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car2467" type="car_passenger" depart="63846.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151"/>
    </vehicle>
    <vehicle id="car2468" type="car_passenger" depart="63864.00">
        <route edges="e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car2469" type="car_passenger" depart="63882.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car2470" type="car_passenger" depart="63900.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car2471" type="car_passenger" depart="63918.00">
        <route edges="-e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car2472" type="car_passenger" depart="63936.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73"/>
    </vehicle>
    <vehicle id="car2473" type="car_passenger" depart="63954.00">
        <route edges="e282 e284 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2474" type="car_passenger" depart="63972.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e347"/>
    </vehicle>
    <vehicle id="car2475" type="car_passenger" depart="63990.00">
        <route edges="e131 e127 e129 e135 e136"/>
    </vehicle>
    <vehicle id="car2476" type="car_passenger" depart="64008.00">
        <route edges="e130 e133 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car2477" type="car_passenger" depart="64026.00">
        <route edges="e352 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car2478" type="car_passenger" depart="64044.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2479" type="car_passenger" depart="64062.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car2480" type="car_passenger" depart="64080.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car2481" type="car_passenger" depart="64098.00">
        <route edges="e25 e23 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2482" type="car_passenger" depart="64116.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car2483" type="car_passenger" depart="64134.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car2484" type="car_passenger" depart="64152.00">
        <route edges="e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car2485" type="car_passenger" depart="64170.00">
        <route edges="e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car2486" type="car_passenger" depart="64188.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car2487" type="car_passenger" depart="64206.00">
        <route edges="-e169 e168 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car2488" type="car_passenger" depart="64224.00">
        <route edges="e319 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car2489" type="car_passenger" depart="64242.00">
        <route edges="e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car2490" type="car_passenger" depart="64260.00">
        <route edges="e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44"/>
    </vehicle>
    <vehicle id="car2491" type="car_passenger" depart="64278.00">
        <route edges="e35 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car2492" type="car_passenger" depart="64296.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car2493" type="car_passenger" depart="64314.00">
        <route edges="-e132 e133 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car2494" type="car_passenger" depart="64332.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car2495" type="car_passenger" depart="64350.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car2496" type="car_passenger" depart="64368.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car2497" type="car_passenger" depart="64386.00">
        <route edges="e167 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car2498" type="car_passenger" depart="64404.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car2499" type="car_passenger" depart="64422.00">
        <route edges="-e169 e168 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car2500" type="car_passenger" depart="64440.00">
        <route edges="e281 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car2501" type="car_passenger" depart="64458.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car2502" type="car_passenger" depart="64476.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car2503" type="car_passenger" depart="64494.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car2504" type="car_passenger" depart="64512.00">
        <route edges="e281 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2505" type="car_passenger" depart="64530.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car2506" type="car_passenger" depart="64548.00">
        <route edges="e319 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2507" type="car_passenger" depart="64566.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car2508" type="car_passenger" depart="64584.00">
        <route edges="e224 e226 e250 e251 -e304 e305"/>
    </vehicle>
    <vehicle id="car2509" type="car_passenger" depart="64602.00">
        <route edges="e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2510" type="car_passenger" depart="64620.00">
        <route edges="e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car2511" type="car_passenger" depart="64638.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2512" type="car_passenger" depart="64656.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124"/>
    </vehicle>
    <vehicle id="car2513" type="car_passenger" depart="64674.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e361"/>
    </vehicle>
    <vehicle id="car2514" type="car_passenger" depart="64692.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car2515" type="car_passenger" depart="64710.00">
        <route edges="e101 e102 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2516" type="car_passenger" depart="64728.00">
        <route edges="e304 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205 e207"/>
    </vehicle>
    <vehicle id="car2517" type="car_passenger" depart="64746.00">
        <route edges="e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68"/>
    </vehicle>
    <vehicle id="car2518" type="car_passenger" depart="64764.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car2519" type="car_passenger" depart="64782.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163"/>
    </vehicle>
    <vehicle id="car2520" type="car_passenger" depart="64800.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car2521" type="car_passenger" depart="64818.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car2522" type="car_passenger" depart="64836.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car2523" type="car_passenger" depart="64854.00">
        <route edges="-e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car2524" type="car_passenger" depart="64872.00">
        <route edges="-e302 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2525" type="car_passenger" depart="64890.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2526" type="car_passenger" depart="64908.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2527" type="car_passenger" depart="64926.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car2528" type="car_passenger" depart="64944.00">
        <route edges="e167 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car2529" type="car_passenger" depart="64962.00">
        <route edges="-e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car2530" type="car_passenger" depart="64980.00">
        <route edges="e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car2531" type="car_passenger" depart="64998.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2532" type="car_passenger" depart="65016.00">
        <route edges="e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2533" type="car_passenger" depart="65034.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74"/>
    </vehicle>
    <vehicle id="car2534" type="car_passenger" depart="65052.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car2535" type="car_passenger" depart="65070.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2536" type="car_passenger" depart="65088.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car2537" type="car_passenger" depart="65106.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2538" type="car_passenger" depart="65124.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car2539" type="car_passenger" depart="65142.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e269"/>
    </vehicle>
    <vehicle id="car2540" type="car_passenger" depart="65160.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car2541" type="car_passenger" depart="65178.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car2542" type="car_passenger" depart="65196.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338"/>
    </vehicle>
    <vehicle id="car2543" type="car_passenger" depart="65214.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car2544" type="car_passenger" depart="65232.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car2545" type="car_passenger" depart="65250.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car2546" type="car_passenger" depart="65268.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2547" type="car_passenger" depart="65286.00">
        <route edges="e285 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car2548" type="car_passenger" depart="65304.00">
        <route edges="e358 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2549" type="car_passenger" depart="65322.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car2550" type="car_passenger" depart="65340.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321 e120"/>
    </vehicle>
    <vehicle id="car2551" type="car_passenger" depart="65358.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car2552" type="car_passenger" depart="65376.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7"/>
    </vehicle>
    <vehicle id="car2553" type="car_passenger" depart="65394.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car2554" type="car_passenger" depart="65412.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43"/>
    </vehicle>
    <vehicle id="car2555" type="car_passenger" depart="65430.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car2556" type="car_passenger" depart="65448.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336"/>
    </vehicle>
    <vehicle id="car2557" type="car_passenger" depart="65466.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car2558" type="car_passenger" depart="65484.00">
        <route edges="e317 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car2559" type="car_passenger" depart="65502.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car2560" type="car_passenger" depart="65520.00">
        <route edges="e178 e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208"/>
    </vehicle>
    <vehicle id="car2561" type="car_passenger" depart="65538.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205 e207"/>
    </vehicle>
    <vehicle id="car2562" type="car_passenger" depart="65556.00">
        <route edges="e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 -e178"/>
    </vehicle>
    <vehicle id="car2563" type="car_passenger" depart="65574.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2564" type="car_passenger" depart="65592.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car2565" type="car_passenger" depart="65610.00">
        <route edges="e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car2566" type="car_passenger" depart="65628.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car2567" type="car_passenger" depart="65646.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car2568" type="car_passenger" depart="65664.00">
        <route edges="e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e69"/>
    </vehicle>
    <vehicle id="car2569" type="car_passenger" depart="65682.00">
        <route edges="e63 e65 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car2570" type="car_passenger" depart="65700.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car2571" type="car_passenger" depart="65718.00">
        <route edges="-e178 e179 e342 e166 e336 e168 e351 -e170 e171"/>
    </vehicle>
    <vehicle id="car2572" type="car_passenger" depart="65736.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car2573" type="car_passenger" depart="65754.00">
        <route edges="-e169 e168 e352 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car2574" type="car_passenger" depart="65772.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car2575" type="car_passenger" depart="65790.00">
        <route edges="e123 e124 e28 e100 e20 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2576" type="car_passenger" depart="65808.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car2577" type="car_passenger" depart="65826.00">
        <route edges="e33 -e102 -e101 -e97 -e95 e96 e93 e327 e89"/>
    </vehicle>
    <vehicle id="car2578" type="car_passenger" depart="65844.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car2579" type="car_passenger" depart="65862.00">
        <route edges="e156 -e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car2580" type="car_passenger" depart="65880.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e308 -e284"/>
    </vehicle>
    <vehicle id="car2581" type="car_passenger" depart="65898.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car2582" type="car_passenger" depart="65916.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 -e304 e306"/>
    </vehicle>
    <vehicle id="car2583" type="car_passenger" depart="65934.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321 e120"/>
    </vehicle>
    <vehicle id="car2584" type="car_passenger" depart="65952.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car2585" type="car_passenger" depart="65970.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2586" type="car_passenger" depart="65988.00">
        <route edges="e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2587" type="car_passenger" depart="66006.00">
        <route edges="e186 e356 e180 e182 e183 -e67"/>
    </vehicle>
    <vehicle id="car2588" type="car_passenger" depart="66024.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car2589" type="car_passenger" depart="66042.00">
        <route edges="e99 e330 e26 e124"/>
    </vehicle>
    <vehicle id="car2590" type="car_passenger" depart="66060.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car2591" type="car_passenger" depart="66078.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car2592" type="car_passenger" depart="66096.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car2593" type="car_passenger" depart="66114.00">
        <route edges="e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car2594" type="car_passenger" depart="66132.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car2595" type="car_passenger" depart="66150.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2596" type="car_passenger" depart="66168.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2597" type="car_passenger" depart="66186.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31"/>
    </vehicle>
    <vehicle id="car2598" type="car_passenger" depart="66204.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39"/>
    </vehicle>
    <vehicle id="car2599" type="car_passenger" depart="66222.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car2600" type="car_passenger" depart="66240.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car2601" type="car_passenger" depart="66258.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car2602" type="car_passenger" depart="66276.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car2603" type="car_passenger" depart="66294.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247 -e249"/>
    </vehicle>
    <vehicle id="car2604" type="car_passenger" depart="66312.00">
        <route edges="e344 e82 e83 e1"/>
    </vehicle>
    <vehicle id="car2605" type="car_passenger" depart="66330.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2606" type="car_passenger" depart="66348.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car2607" type="car_passenger" depart="66366.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44"/>
    </vehicle>
    <vehicle id="car2608" type="car_passenger" depart="66384.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car2609" type="car_passenger" depart="66402.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car2610" type="car_passenger" depart="66420.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car2611" type="car_passenger" depart="66438.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103"/>
    </vehicle>
    <vehicle id="car2612" type="car_passenger" depart="66456.00">
        <route edges="-e152 e151 e154 -e137 e136 e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car2613" type="car_passenger" depart="66474.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52"/>
    </vehicle>
    <vehicle id="car2614" type="car_passenger" depart="66492.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2615" type="car_passenger" depart="66510.00">
        <route edges="e94 e95 e97 e101 e102 e104 e105"/>
    </vehicle>
    <vehicle id="car2616" type="car_passenger" depart="66528.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2617" type="car_passenger" depart="66546.00">
        <route edges="e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car2618" type="car_passenger" depart="66564.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2619" type="car_passenger" depart="66582.00">
        <route edges="e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car2620" type="car_passenger" depart="66600.00">
        <route edges="e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car2621" type="car_passenger" depart="66618.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2622" type="car_passenger" depart="66636.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car2623" type="car_passenger" depart="66654.00">
        <route edges="e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2624" type="car_passenger" depart="66672.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car2625" type="car_passenger" depart="66690.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car2626" type="car_passenger" depart="66708.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car2627" type="car_passenger" depart="66726.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car2628" type="car_passenger" depart="66744.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car2629" type="car_passenger" depart="66762.00">
        <route edges="-e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car2630" type="car_passenger" depart="66780.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e30 e74 e75"/>
    </vehicle>
    <vehicle id="car2631" type="car_passenger" depart="66798.00">
        <route edges="e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79"/>
    </vehicle>
    <vehicle id="car2632" type="car_passenger" depart="66816.00">
        <route edges="e199 e200 e350 e346 -e203"/>
    </vehicle>
    <vehicle id="car2633" type="car_passenger" depart="66834.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car2634" type="car_passenger" depart="66852.00">
        <route edges="e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car2635" type="car_passenger" depart="66870.00">
        <route edges="e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2636" type="car_passenger" depart="66888.00">
        <route edges="e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car2637" type="car_passenger" depart="66906.00">
        <route edges="e189 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car2638" type="car_passenger" depart="66924.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car2639" type="car_passenger" depart="66942.00">
        <route edges="e177 -e169 e168 e351 -e170 e171 e172 e174 -e61"/>
    </vehicle>
    <vehicle id="car2640" type="car_passenger" depart="66960.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254"/>
    </vehicle>
    <vehicle id="car2641" type="car_passenger" depart="66978.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2642" type="car_passenger" depart="66996.00">
        <route edges="e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2643" type="car_passenger" depart="67014.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car2644" type="car_passenger" depart="67032.00">
        <route edges="e181 e159 e331 e336 e168 e351 -e170 e171"/>
    </vehicle>
    <vehicle id="car2645" type="car_passenger" depart="67050.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car2646" type="car_passenger" depart="67068.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car2647" type="car_passenger" depart="67086.00">
        <route edges="e98 e100 e20 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car2648" type="car_passenger" depart="67104.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car2649" type="car_passenger" depart="67122.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car2650" type="car_passenger" depart="67140.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115"/>
    </vehicle>
    <vehicle id="car2651" type="car_passenger" depart="67158.00">
        <route edges="-e64 e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189 e188 e190"/>
    </vehicle>
    <vehicle id="car2652" type="car_passenger" depart="67176.00">
        <route edges="e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206 e203"/>
    </vehicle>
    <vehicle id="car2653" type="car_passenger" depart="67194.00">
        <route edges="e121 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car2654" type="car_passenger" depart="67212.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2655" type="car_passenger" depart="67230.00">
        <route edges="-e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car2656" type="car_passenger" depart="67248.00">
        <route edges="e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154"/>
    </vehicle>
    <vehicle id="car2657" type="car_passenger" depart="67266.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car2658" type="car_passenger" depart="67284.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car2659" type="car_passenger" depart="67302.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car2660" type="car_passenger" depart="67320.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car2661" type="car_passenger" depart="67338.00">
        <route edges="e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car2662" type="car_passenger" depart="67356.00">
        <route edges="e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2663" type="car_passenger" depart="67374.00">
        <route edges="e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45"/>
    </vehicle>
    <vehicle id="car2664" type="car_passenger" depart="67392.00">
        <route edges="e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car2665" type="car_passenger" depart="67410.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car2666" type="car_passenger" depart="67428.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car2667" type="car_passenger" depart="67446.00">
        <route edges="e7 e8 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2668" type="car_passenger" depart="67464.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52"/>
    </vehicle>
    <vehicle id="car2669" type="car_passenger" depart="67482.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car2670" type="car_passenger" depart="67500.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car2671" type="car_passenger" depart="67518.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2672" type="car_passenger" depart="67536.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car2673" type="car_passenger" depart="67554.00">
        <route edges="e280 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car2674" type="car_passenger" depart="67572.00">
        <route edges="e114 -e40 e39 e119 e71 e116"/>
    </vehicle>
    <vehicle id="car2675" type="car_passenger" depart="67590.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car2676" type="car_passenger" depart="67608.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car2677" type="car_passenger" depart="67626.00">
        <route edges="e206 e203 e353 e347 e214 e326"/>
    </vehicle>
    <vehicle id="car2678" type="car_passenger" depart="67644.00">
        <route edges="e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2679" type="car_passenger" depart="67662.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36"/>
    </vehicle>
    <vehicle id="car2680" type="car_passenger" depart="67680.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2681" type="car_passenger" depart="67698.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car2682" type="car_passenger" depart="67716.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car2683" type="car_passenger" depart="67734.00">
        <route edges="-e93 e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e220"/>
    </vehicle>
    <vehicle id="car2684" type="car_passenger" depart="67752.00">
        <route edges="-e178 e179 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car2685" type="car_passenger" depart="67770.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car2686" type="car_passenger" depart="67788.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222 -e282"/>
    </vehicle>
    <vehicle id="car2687" type="car_passenger" depart="67806.00">
        <route edges="-e134 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2688" type="car_passenger" depart="67824.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car2689" type="car_passenger" depart="67842.00">
        <route edges="e1 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2690" type="car_passenger" depart="67860.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car2691" type="car_passenger" depart="67878.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car2692" type="car_passenger" depart="67896.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2693" type="car_passenger" depart="67914.00">
        <route edges="e60 e64 e177 -e169 e168 e352 e335"/>
    </vehicle>
    <vehicle id="car2694" type="car_passenger" depart="67932.00">
        <route edges="-e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car2695" type="car_passenger" depart="67950.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car2696" type="car_passenger" depart="67968.00">
        <route edges="e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2697" type="car_passenger" depart="67986.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car2698" type="car_passenger" depart="68004.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car2699" type="car_passenger" depart="68022.00">
        <route edges="e178 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car2700" type="car_passenger" depart="68040.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120"/>
    </vehicle>
    <vehicle id="car2701" type="car_passenger" depart="68058.00">
        <route edges="e212 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car2702" type="car_passenger" depart="68076.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2703" type="car_passenger" depart="68094.00">
        <route edges="e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car2704" type="car_passenger" depart="68112.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car2705" type="car_passenger" depart="68130.00">
        <route edges="-e134 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2706" type="car_passenger" depart="68148.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2707" type="car_passenger" depart="68166.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65"/>
    </vehicle>
    <vehicle id="car2708" type="car_passenger" depart="68184.00">
        <route edges="-e284 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car2709" type="car_passenger" depart="68202.00">
        <route edges="e200 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car2710" type="car_passenger" depart="68220.00">
        <route edges="e315 e254 e317 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car2711" type="car_passenger" depart="68238.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217"/>
    </vehicle>
    <vehicle id="car2712" type="car_passenger" depart="68256.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car2713" type="car_passenger" depart="68274.00">
        <route edges="-e141 e142 e150 e158 e355 e159 e331 e335 e341 e160"/>
    </vehicle>
    <vehicle id="car2714" type="car_passenger" depart="68292.00">
        <route edges="e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car2715" type="car_passenger" depart="68310.00">
        <route edges="e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car2716" type="car_passenger" depart="68328.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2717" type="car_passenger" depart="68346.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car2718" type="car_passenger" depart="68364.00">
        <route edges="e252 e297 -e226 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car2719" type="car_passenger" depart="68382.00">
        <route edges="e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21"/>
    </vehicle>
    <vehicle id="car2720" type="car_passenger" depart="68400.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car2721" type="car_passenger" depart="68418.00">
        <route edges="e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car2722" type="car_passenger" depart="68436.00">
        <route edges="e184 -e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car2723" type="car_passenger" depart="68454.00">
        <route edges="e192 e325 e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2724" type="car_passenger" depart="68472.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e257"/>
    </vehicle>
    <vehicle id="car2725" type="car_passenger" depart="68490.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car2726" type="car_passenger" depart="68508.00">
        <route edges="e116 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338"/>
    </vehicle>
    <vehicle id="car2727" type="car_passenger" depart="68526.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car2728" type="car_passenger" depart="68544.00">
        <route edges="e112 -e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e336 e169"/>
    </vehicle>
    <vehicle id="car2729" type="car_passenger" depart="68562.00">
        <route edges="e193 -e191 e192 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car2730" type="car_passenger" depart="68580.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car2731" type="car_passenger" depart="68598.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car2732" type="car_passenger" depart="68616.00">
        <route edges="-e219 e220 e256 e363 e191 e318"/>
    </vehicle>
    <vehicle id="car2733" type="car_passenger" depart="68634.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car2734" type="car_passenger" depart="68652.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 -e190"/>
    </vehicle>
    <vehicle id="car2735" type="car_passenger" depart="68670.00">
        <route edges="-e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car2736" type="car_passenger" depart="68688.00">
        <route edges="e146 -e70 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car2737" type="car_passenger" depart="68706.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2738" type="car_passenger" depart="68724.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2739" type="car_passenger" depart="68742.00">
        <route edges="e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car2740" type="car_passenger" depart="68760.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e137"/>
    </vehicle>
    <vehicle id="car2741" type="car_passenger" depart="68778.00">
        <route edges="e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car2742" type="car_passenger" depart="68796.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car2743" type="car_passenger" depart="68814.00">
        <route edges="e112 -e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365 e330"/>
    </vehicle>
    <vehicle id="car2744" type="car_passenger" depart="68832.00">
        <route edges="e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car2745" type="car_passenger" depart="68850.00">
        <route edges="e166 e336 e169 e176 -e64 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car2746" type="car_passenger" depart="68868.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343"/>
    </vehicle>
    <vehicle id="car2747" type="car_passenger" depart="68886.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car2748" type="car_passenger" depart="68904.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car2749" type="car_passenger" depart="68922.00">
        <route edges="e42 e43 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car2750" type="car_passenger" depart="68940.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279 -e257"/>
    </vehicle>
    <vehicle id="car2751" type="car_passenger" depart="68958.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76"/>
    </vehicle>
    <vehicle id="car2752" type="car_passenger" depart="68976.00">
        <route edges="-e301 -e298 e300 -e304 e306 -e308"/>
    </vehicle>
    <vehicle id="car2753" type="car_passenger" depart="68994.00">
        <route edges="e356 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2754" type="car_passenger" depart="69012.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car2755" type="car_passenger" depart="69030.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car2756" type="car_passenger" depart="69048.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car2757" type="car_passenger" depart="69066.00">
        <route edges="e59 -e44 e45 e60 e63 e67 e339"/>
    </vehicle>
    <vehicle id="car2758" type="car_passenger" depart="69084.00">
        <route edges="e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28"/>
    </vehicle>
    <vehicle id="car2759" type="car_passenger" depart="69102.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car2760" type="car_passenger" depart="69120.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223"/>
    </vehicle>
    <vehicle id="car2761" type="car_passenger" depart="69138.00">
        <route edges="e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2762" type="car_passenger" depart="69156.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car2763" type="car_passenger" depart="69174.00">
        <route edges="e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car2764" type="car_passenger" depart="69192.00">
        <route edges="e361 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202 -e200 e201 -e197"/>
    </vehicle>
    <vehicle id="car2765" type="car_passenger" depart="69210.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car2766" type="car_passenger" depart="69228.00">
        <route edges="e83 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19"/>
    </vehicle>
    <vehicle id="car2767" type="car_passenger" depart="69246.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car2768" type="car_passenger" depart="69264.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car2769" type="car_passenger" depart="69282.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car2770" type="car_passenger" depart="69300.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car2771" type="car_passenger" depart="69318.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car2772" type="car_passenger" depart="69336.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car2773" type="car_passenger" depart="69354.00">
        <route edges="e365 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car2774" type="car_passenger" depart="69372.00">
        <route edges="e78 e123 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car2775" type="car_passenger" depart="69390.00">
        <route edges="e75 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car2776" type="car_passenger" depart="69408.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car2777" type="car_passenger" depart="69426.00">
        <route edges="-e70 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2778" type="car_passenger" depart="69444.00">
        <route edges="-e104 -e102 -e101 -e97 -e12 e11 e14 e19 -e23 e24"/>
    </vehicle>
    <vehicle id="car2779" type="car_passenger" depart="69462.00">
        <route edges="e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car2780" type="car_passenger" depart="69480.00">
        <route edges="-e301 -e298 e300 -e304 e305 -e254"/>
    </vehicle>
    <vehicle id="car2781" type="car_passenger" depart="69498.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car2782" type="car_passenger" depart="69516.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 -e151 e152"/>
    </vehicle>
    <vehicle id="car2783" type="car_passenger" depart="69534.00">
        <route edges="-e208 e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car2784" type="car_passenger" depart="69552.00">
        <route edges="-e18 -e16 e15 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car2785" type="car_passenger" depart="69570.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car2786" type="car_passenger" depart="69588.00">
        <route edges="e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car2787" type="car_passenger" depart="69606.00">
        <route edges="e141 e143 e144"/>
    </vehicle>
    <vehicle id="car2788" type="car_passenger" depart="69624.00">
        <route edges="-e293 -e291 e292 -e288 e289 -e221 e222 e284"/>
    </vehicle>
    <vehicle id="car2789" type="car_passenger" depart="69642.00">
        <route edges="e315 e253 e255 -e280"/>
    </vehicle>
    <vehicle id="car2790" type="car_passenger" depart="69660.00">
        <route edges="e307 e215 e148 e57 -e54 e55 -e208 e209 -e205"/>
    </vehicle>
    <vehicle id="car2791" type="car_passenger" depart="69678.00">
        <route edges="e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204 e205 e207 e208"/>
    </vehicle>
    <vehicle id="car2792" type="car_passenger" depart="69696.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 -e189"/>
    </vehicle>
    <vehicle id="car2793" type="car_passenger" depart="69714.00">
        <route edges="e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car2794" type="car_passenger" depart="69732.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2795" type="car_passenger" depart="69750.00">
        <route edges="e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car2796" type="car_passenger" depart="69768.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car2797" type="car_passenger" depart="69786.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car2798" type="car_passenger" depart="69804.00">
        <route edges="-e205 e206 e203 e353 e347 e214 e326 e364 e217 e220"/>
    </vehicle>
    <vehicle id="car2799" type="car_passenger" depart="69822.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2800" type="car_passenger" depart="69840.00">
        <route edges="e166 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car2801" type="car_passenger" depart="69858.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2802" type="car_passenger" depart="69876.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car2803" type="car_passenger" depart="69894.00">
        <route edges="e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car2804" type="car_passenger" depart="69912.00">
        <route edges="-e12 e11 e13 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car2805" type="car_passenger" depart="69930.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car2806" type="car_passenger" depart="69948.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car2807" type="car_passenger" depart="69966.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e317"/>
    </vehicle>
    <vehicle id="car2808" type="car_passenger" depart="69984.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2809" type="car_passenger" depart="70002.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car2810" type="car_passenger" depart="70020.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2811" type="car_passenger" depart="70038.00">
        <route edges="e162 -e324 -e195 e196 e193 -e191 e192"/>
    </vehicle>
    <vehicle id="car2812" type="car_passenger" depart="70056.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car2813" type="car_passenger" depart="70074.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54 e56"/>
    </vehicle>
    <vehicle id="car2814" type="car_passenger" depart="70092.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2815" type="car_passenger" depart="70110.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car2816" type="car_passenger" depart="70128.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car2817" type="car_passenger" depart="70146.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car2818" type="car_passenger" depart="70164.00">
        <route edges="e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car2819" type="car_passenger" depart="70182.00">
        <route edges="-e38 e37 e320"/>
    </vehicle>
    <vehicle id="car2820" type="car_passenger" depart="70200.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car2821" type="car_passenger" depart="70218.00">
        <route edges="-e178 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car2822" type="car_passenger" depart="70236.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car2823" type="car_passenger" depart="70254.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2824" type="car_passenger" depart="70272.00">
        <route edges="e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car2825" type="car_passenger" depart="70290.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e45 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car2826" type="car_passenger" depart="70308.00">
        <route edges="e300 -e304 e306 -e308 e309"/>
    </vehicle>
    <vehicle id="car2827" type="car_passenger" depart="70326.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car2828" type="car_passenger" depart="70344.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2829" type="car_passenger" depart="70362.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car2830" type="car_passenger" depart="70380.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car2831" type="car_passenger" depart="70398.00">
        <route edges="e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car2832" type="car_passenger" depart="70416.00">
        <route edges="-e205 e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163"/>
    </vehicle>
    <vehicle id="car2833" type="car_passenger" depart="70434.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car2834" type="car_passenger" depart="70452.00">
        <route edges="e22 e98 -e28 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car2835" type="car_passenger" depart="70470.00">
        <route edges="e130 e132 -e134"/>
    </vehicle>
    <vehicle id="car2836" type="car_passenger" depart="70488.00">
        <route edges="-e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2837" type="car_passenger" depart="70506.00">
        <route edges="e177 -e169 e168 e351 -e170 e171 e172 e174 -e61 e60"/>
    </vehicle>
    <vehicle id="car2838" type="car_passenger" depart="70524.00">
        <route edges="e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car2839" type="car_passenger" depart="70542.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237"/>
    </vehicle>
    <vehicle id="car2840" type="car_passenger" depart="70560.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car2841" type="car_passenger" depart="70578.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car2842" type="car_passenger" depart="70596.00">
        <route edges="e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car2843" type="car_passenger" depart="70614.00">
        <route edges="e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car2844" type="car_passenger" depart="70632.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car2845" type="car_passenger" depart="70650.00">
        <route edges="e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2846" type="car_passenger" depart="70668.00">
        <route edges="-e279 e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2847" type="car_passenger" depart="70686.00">
        <route edges="e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car2848" type="car_passenger" depart="70704.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2849" type="car_passenger" depart="70722.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car2850" type="car_passenger" depart="70740.00">
        <route edges="e197 e199 e200 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car2851" type="car_passenger" depart="70758.00">
        <route edges="e1 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2852" type="car_passenger" depart="70776.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159"/>
    </vehicle>
    <vehicle id="car2853" type="car_passenger" depart="70794.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car2854" type="car_passenger" depart="70812.00">
        <route edges="-e189 e188 e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car2855" type="car_passenger" depart="70830.00">
        <route edges="e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15"/>
    </vehicle>
    <vehicle id="car2856" type="car_passenger" depart="70848.00">
        <route edges="e186 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2857" type="car_passenger" depart="70866.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2858" type="car_passenger" depart="70884.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car2859" type="car_passenger" depart="70902.00">
        <route edges="e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car2860" type="car_passenger" depart="70920.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car2861" type="car_passenger" depart="70938.00">
        <route edges="e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car2862" type="car_passenger" depart="70956.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car2863" type="car_passenger" depart="70974.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car2864" type="car_passenger" depart="70992.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229"/>
    </vehicle>
    <vehicle id="car2865" type="car_passenger" depart="71010.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car2866" type="car_passenger" depart="71028.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car2867" type="car_passenger" depart="71046.00">
        <route edges="e113 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2868" type="car_passenger" depart="71064.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car2869" type="car_passenger" depart="71082.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car2870" type="car_passenger" depart="71100.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car2871" type="car_passenger" depart="71118.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21"/>
    </vehicle>
    <vehicle id="car2872" type="car_passenger" depart="71136.00">
        <route edges="e309 e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149"/>
    </vehicle>
    <vehicle id="car2873" type="car_passenger" depart="71154.00">
        <route edges="e147 -e144 e145 -e141 e142 e150"/>
    </vehicle>
    <vehicle id="car2874" type="car_passenger" depart="71172.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car2875" type="car_passenger" depart="71190.00">
        <route edges="e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car2876" type="car_passenger" depart="71208.00">
        <route edges="e5 e7 e8 e10 e11 e13 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car2877" type="car_passenger" depart="71226.00">
        <route edges="e253 e255 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car2878" type="car_passenger" depart="71244.00">
        <route edges="e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car2879" type="car_passenger" depart="71262.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2880" type="car_passenger" depart="71280.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2881" type="car_passenger" depart="71298.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car2882" type="car_passenger" depart="71316.00">
        <route edges="e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54"/>
    </vehicle>
    <vehicle id="car2883" type="car_passenger" depart="71334.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car2884" type="car_passenger" depart="71352.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247 -e249"/>
    </vehicle>
    <vehicle id="car2885" type="car_passenger" depart="71370.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car2886" type="car_passenger" depart="71388.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car2887" type="car_passenger" depart="71406.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27"/>
    </vehicle>
    <vehicle id="car2888" type="car_passenger" depart="71424.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car2889" type="car_passenger" depart="71442.00">
        <route edges="-e257 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car2890" type="car_passenger" depart="71460.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car2891" type="car_passenger" depart="71478.00">
        <route edges="e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car2892" type="car_passenger" depart="71496.00">
        <route edges="e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car2893" type="car_passenger" depart="71514.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car2894" type="car_passenger" depart="71532.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car2895" type="car_passenger" depart="71550.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car2896" type="car_passenger" depart="71568.00">
        <route edges="e186 e355 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car2897" type="car_passenger" depart="71586.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79"/>
    </vehicle>
    <vehicle id="car2898" type="car_passenger" depart="71604.00">
        <route edges="e216 -e203"/>
    </vehicle>
    <vehicle id="car2899" type="car_passenger" depart="71622.00">
        <route edges="-e238 e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car2900" type="car_passenger" depart="71640.00">
        <route edges="-e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car2901" type="car_passenger" depart="71658.00">
        <route edges="-e294 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car2902" type="car_passenger" depart="71676.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car2903" type="car_passenger" depart="71694.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73"/>
    </vehicle>
    <vehicle id="car2904" type="car_passenger" depart="71712.00">
        <route edges="e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car2905" type="car_passenger" depart="71730.00">
        <route edges="e141 e143 e144 e146 -e70 e68"/>
    </vehicle>
    <vehicle id="car2906" type="car_passenger" depart="71748.00">
        <route edges="e42 e43 e45 e61 e185 -e172 e173 e170 e358"/>
    </vehicle>
    <vehicle id="car2907" type="car_passenger" depart="71766.00">
        <route edges="e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2908" type="car_passenger" depart="71784.00">
        <route edges="e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193"/>
    </vehicle>
    <vehicle id="car2909" type="car_passenger" depart="71802.00">
        <route edges="-e221 e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 -e178"/>
    </vehicle>
    <vehicle id="car2910" type="car_passenger" depart="71820.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e238"/>
    </vehicle>
    <vehicle id="car2911" type="car_passenger" depart="71838.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 -e300 -e296"/>
    </vehicle>
    <vehicle id="car2912" type="car_passenger" depart="71856.00">
        <route edges="e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car2913" type="car_passenger" depart="71874.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2914" type="car_passenger" depart="71892.00">
        <route edges="e77 e79 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car2915" type="car_passenger" depart="71910.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240"/>
    </vehicle>
    <vehicle id="car2916" type="car_passenger" depart="71928.00">
        <route edges="e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car2917" type="car_passenger" depart="71946.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car2918" type="car_passenger" depart="71964.00">
        <route edges="-e134 e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car2919" type="car_passenger" depart="71982.00">
        <route edges="-e144 e145 -e141 e142 e150 e158 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car2920" type="car_passenger" depart="72000.00">
        <route edges="e362 e46 e48 e49 e51 e52 e54 e56"/>
    </vehicle>
    <vehicle id="car2921" type="car_passenger" depart="72018.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car2922" type="car_passenger" depart="72036.00">
        <route edges="e189 e326 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car2923" type="car_passenger" depart="72054.00">
        <route edges="e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e305"/>
    </vehicle>
    <vehicle id="car2924" type="car_passenger" depart="72072.00">
        <route edges="e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car2925" type="car_passenger" depart="72090.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car2926" type="car_passenger" depart="72108.00">
        <route edges="e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car2927" type="car_passenger" depart="72126.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2928" type="car_passenger" depart="72144.00">
        <route edges="e215 e148 e57 -e54 e55 -e208"/>
    </vehicle>
    <vehicle id="car2929" type="car_passenger" depart="72162.00">
        <route edges="e178 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car2930" type="car_passenger" depart="72180.00">
        <route edges="e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 -e222"/>
    </vehicle>
    <vehicle id="car2931" type="car_passenger" depart="72198.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61"/>
    </vehicle>
    <vehicle id="car2932" type="car_passenger" depart="72216.00">
        <route edges="e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car2933" type="car_passenger" depart="72234.00">
        <route edges="e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car2934" type="car_passenger" depart="72252.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car2935" type="car_passenger" depart="72270.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car2936" type="car_passenger" depart="72288.00">
        <route edges="-e67 e65 e42 e43 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car2937" type="car_passenger" depart="72306.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car2938" type="car_passenger" depart="72324.00">
        <route edges="e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car2939" type="car_passenger" depart="72342.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car2940" type="car_passenger" depart="72360.00">
        <route edges="-e222 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car2941" type="car_passenger" depart="72378.00">
        <route edges="e222 -e282 e283 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car2942" type="car_passenger" depart="72396.00">
        <route edges="e126 e127 e128 e130 e133 -e136"/>
    </vehicle>
    <vehicle id="car2943" type="car_passenger" depart="72414.00">
        <route edges="e284 e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car2944" type="car_passenger" depart="72432.00">
        <route edges="e340 -e67 e66 e68"/>
    </vehicle>
    <vehicle id="car2945" type="car_passenger" depart="72450.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car2946" type="car_passenger" depart="72468.00">
        <route edges="e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car2947" type="car_passenger" depart="72486.00">
        <route edges="e297 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car2948" type="car_passenger" depart="72504.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car2949" type="car_passenger" depart="72522.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car2950" type="car_passenger" depart="72540.00">
        <route edges="e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car2951" type="car_passenger" depart="72558.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355"/>
    </vehicle>
    <vehicle id="car2952" type="car_passenger" depart="72576.00">
        <route edges="-e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car2953" type="car_passenger" depart="72594.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car2954" type="car_passenger" depart="72612.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 -e178"/>
    </vehicle>
    <vehicle id="car2955" type="car_passenger" depart="72630.00">
        <route edges="e110 -e38 e37 e321 e120 e125 e72 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car2956" type="car_passenger" depart="72648.00">
        <route edges="e343 e10 e11 e14 e19 -e21"/>
    </vehicle>
    <vehicle id="car2957" type="car_passenger" depart="72666.00">
        <route edges="e115 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353"/>
    </vehicle>
    <vehicle id="car2958" type="car_passenger" depart="72684.00">
        <route edges="e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car2959" type="car_passenger" depart="72702.00">
        <route edges="e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car2960" type="car_passenger" depart="72720.00">
        <route edges="e163 e165 e197 e199 e200 e349"/>
    </vehicle>
    <vehicle id="car2961" type="car_passenger" depart="72738.00">
        <route edges="e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345"/>
    </vehicle>
    <vehicle id="car2962" type="car_passenger" depart="72756.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car2963" type="car_passenger" depart="72774.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189"/>
    </vehicle>
    <vehicle id="car2964" type="car_passenger" depart="72792.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car2965" type="car_passenger" depart="72810.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car2966" type="car_passenger" depart="72828.00">
        <route edges="-e61 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car2967" type="car_passenger" depart="72846.00">
        <route edges="e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car2968" type="car_passenger" depart="72864.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car2969" type="car_passenger" depart="72882.00">
        <route edges="e12 e97"/>
    </vehicle>
    <vehicle id="car2970" type="car_passenger" depart="72900.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car2971" type="car_passenger" depart="72918.00">
        <route edges="e167 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car2972" type="car_passenger" depart="72936.00">
        <route edges="e95 -e12 e11 e13 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car2973" type="car_passenger" depart="72954.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car2974" type="car_passenger" depart="72972.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car2975" type="car_passenger" depart="72990.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car2976" type="car_passenger" depart="73008.00">
        <route edges="e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car2977" type="car_passenger" depart="73026.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car2978" type="car_passenger" depart="73044.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2979" type="car_passenger" depart="73062.00">
        <route edges="-e299 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car2980" type="car_passenger" depart="73080.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365 e330"/>
    </vehicle>
    <vehicle id="car2981" type="car_passenger" depart="73098.00">
        <route edges="e48 e49 e51 e52 e55 e210"/>
    </vehicle>
    <vehicle id="car2982" type="car_passenger" depart="73116.00">
        <route edges="-e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e249"/>
    </vehicle>
    <vehicle id="car2983" type="car_passenger" depart="73134.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car2984" type="car_passenger" depart="73152.00">
        <route edges="e80 e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car2985" type="car_passenger" depart="73170.00">
        <route edges="e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266"/>
    </vehicle>
    <vehicle id="car2986" type="car_passenger" depart="73188.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car2987" type="car_passenger" depart="73206.00">
        <route edges="-e279 e280 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car2988" type="car_passenger" depart="73224.00">
        <route edges="e71 e116 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car2989" type="car_passenger" depart="73242.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2990" type="car_passenger" depart="73260.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car2991" type="car_passenger" depart="73278.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car2992" type="car_passenger" depart="73296.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car2993" type="car_passenger" depart="73314.00">
        <route edges="e297 -e226 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car2994" type="car_passenger" depart="73332.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car2995" type="car_passenger" depart="73350.00">
        <route edges="e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365"/>
    </vehicle>
    <vehicle id="car2996" type="car_passenger" depart="73368.00">
        <route edges="-e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car2997" type="car_passenger" depart="73386.00">
        <route edges="e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222"/>
    </vehicle>
    <vehicle id="car2998" type="car_passenger" depart="73404.00">
        <route edges="e122 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e332"/>
    </vehicle>
    <vehicle id="car2999" type="car_passenger" depart="73422.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car3000" type="car_passenger" depart="73440.00">
        <route edges="e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3001" type="car_passenger" depart="73458.00">
        <route edges="e319 -e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3002" type="car_passenger" depart="73476.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car3003" type="car_passenger" depart="73494.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car3004" type="car_passenger" depart="73512.00">
        <route edges="e29 e31 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356"/>
    </vehicle>
    <vehicle id="car3005" type="car_passenger" depart="73530.00">
        <route edges="e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car3006" type="car_passenger" depart="73548.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e208"/>
    </vehicle>
    <vehicle id="car3007" type="car_passenger" depart="73566.00">
        <route edges="e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134"/>
    </vehicle>
    <vehicle id="car3008" type="car_passenger" depart="73584.00">
        <route edges="e170 e358 e352 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car3009" type="car_passenger" depart="73602.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car3010" type="car_passenger" depart="73620.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3011" type="car_passenger" depart="73638.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3012" type="car_passenger" depart="73656.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e254 e317"/>
    </vehicle>
    <vehicle id="car3013" type="car_passenger" depart="73674.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145"/>
    </vehicle>
    <vehicle id="car3014" type="car_passenger" depart="73692.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car3015" type="car_passenger" depart="73710.00">
        <route edges="e189 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car3016" type="car_passenger" depart="73728.00">
        <route edges="e210 e216 e353"/>
    </vehicle>
    <vehicle id="car3017" type="car_passenger" depart="73746.00">
        <route edges="-e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83"/>
    </vehicle>
    <vehicle id="car3018" type="car_passenger" depart="73764.00">
        <route edges="e184 -e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3019" type="car_passenger" depart="73782.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car3020" type="car_passenger" depart="73800.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car3021" type="car_passenger" depart="73818.00">
        <route edges="e202 e350 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car3022" type="car_passenger" depart="73836.00">
        <route edges="e53 -e49 e50 -e46 e47 -e361"/>
    </vehicle>
    <vehicle id="car3023" type="car_passenger" depart="73854.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car3024" type="car_passenger" depart="73872.00">
        <route edges="-e243 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car3025" type="car_passenger" depart="73890.00">
        <route edges="e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car3026" type="car_passenger" depart="73908.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e13 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car3027" type="car_passenger" depart="73926.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car3028" type="car_passenger" depart="73944.00">
        <route edges="-e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221"/>
    </vehicle>
    <vehicle id="car3029" type="car_passenger" depart="73962.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car3030" type="car_passenger" depart="73980.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car3031" type="car_passenger" depart="73998.00">
        <route edges="e140 e142 e150 e158 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car3032" type="car_passenger" depart="74016.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car3033" type="car_passenger" depart="74034.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52"/>
    </vehicle>
    <vehicle id="car3034" type="car_passenger" depart="74052.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e39 e118"/>
    </vehicle>
    <vehicle id="car3035" type="car_passenger" depart="74070.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car3036" type="car_passenger" depart="74088.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car3037" type="car_passenger" depart="74106.00">
        <route edges="e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58"/>
    </vehicle>
    <vehicle id="car3038" type="car_passenger" depart="74124.00">
        <route edges="e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car3039" type="car_passenger" depart="74142.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27"/>
    </vehicle>
    <vehicle id="car3040" type="car_passenger" depart="74160.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3041" type="car_passenger" depart="74178.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354"/>
    </vehicle>
    <vehicle id="car3042" type="car_passenger" depart="74196.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e361"/>
    </vehicle>
    <vehicle id="car3043" type="car_passenger" depart="74214.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car3044" type="car_passenger" depart="74232.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car3045" type="car_passenger" depart="74250.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car3046" type="car_passenger" depart="74268.00">
        <route edges="e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car3047" type="car_passenger" depart="74286.00">
        <route edges="-e70 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car3048" type="car_passenger" depart="74304.00">
        <route edges="e224 e226 e250 e251 -e304 e306 -e317"/>
    </vehicle>
    <vehicle id="car3049" type="car_passenger" depart="74322.00">
        <route edges="-e183 e184 -e180 e181 e159 -e178"/>
    </vehicle>
    <vehicle id="car3050" type="car_passenger" depart="74340.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3051" type="car_passenger" depart="74358.00">
        <route edges="e213 e345 e202 -e200"/>
    </vehicle>
    <vehicle id="car3052" type="car_passenger" depart="74376.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car3053" type="car_passenger" depart="74394.00">
        <route edges="e297 e250 e251 e315 e253 e255 -e219 e220 e256"/>
    </vehicle>
    <vehicle id="car3054" type="car_passenger" depart="74412.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car3055" type="car_passenger" depart="74430.00">
        <route edges="e350 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3056" type="car_passenger" depart="74448.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car3057" type="car_passenger" depart="74466.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168"/>
    </vehicle>
    <vehicle id="car3058" type="car_passenger" depart="74484.00">
        <route edges="e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10"/>
    </vehicle>
    <vehicle id="car3059" type="car_passenger" depart="74502.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33"/>
    </vehicle>
    <vehicle id="car3060" type="car_passenger" depart="74520.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153"/>
    </vehicle>
    <vehicle id="car3061" type="car_passenger" depart="74538.00">
        <route edges="e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car3062" type="car_passenger" depart="74556.00">
        <route edges="e8 e10 e11 e14 e19"/>
    </vehicle>
    <vehicle id="car3063" type="car_passenger" depart="74574.00">
        <route edges="e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car3064" type="car_passenger" depart="74592.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car3065" type="car_passenger" depart="74610.00">
        <route edges="e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3066" type="car_passenger" depart="74628.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car3067" type="car_passenger" depart="74646.00">
        <route edges="e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236"/>
    </vehicle>
    <vehicle id="car3068" type="car_passenger" depart="74664.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car3069" type="car_passenger" depart="74682.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202"/>
    </vehicle>
    <vehicle id="car3070" type="car_passenger" depart="74700.00">
        <route edges="e358 e352 e337 e332 e187 e356 e181"/>
    </vehicle>
    <vehicle id="car3071" type="car_passenger" depart="74718.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car3072" type="car_passenger" depart="74736.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e280 e279"/>
    </vehicle>
    <vehicle id="car3073" type="car_passenger" depart="74754.00">
        <route edges="e196 e193 -e191 e192 e326 e364"/>
    </vehicle>
    <vehicle id="car3074" type="car_passenger" depart="74772.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3075" type="car_passenger" depart="74790.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272"/>
    </vehicle>
    <vehicle id="car3076" type="car_passenger" depart="74808.00">
        <route edges="e199 e200 e350 e346 e354 -e210 -e208"/>
    </vehicle>
    <vehicle id="car3077" type="car_passenger" depart="74826.00">
        <route edges="e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car3078" type="car_passenger" depart="74844.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car3079" type="car_passenger" depart="74862.00">
        <route edges="-e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332"/>
    </vehicle>
    <vehicle id="car3080" type="car_passenger" depart="74880.00">
        <route edges="e190 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car3081" type="car_passenger" depart="74898.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car3082" type="car_passenger" depart="74916.00">
        <route edges="e123 e124 e28 -e98 e99 e329 e21"/>
    </vehicle>
    <vehicle id="car3083" type="car_passenger" depart="74934.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e33"/>
    </vehicle>
    <vehicle id="car3084" type="car_passenger" depart="74952.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car3085" type="car_passenger" depart="74970.00">
        <route edges="e365 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168"/>
    </vehicle>
    <vehicle id="car3086" type="car_passenger" depart="74988.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car3087" type="car_passenger" depart="75006.00">
        <route edges="e98 e100 e20 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3088" type="car_passenger" depart="75024.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car3089" type="car_passenger" depart="75042.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car3090" type="car_passenger" depart="75060.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car3091" type="car_passenger" depart="75078.00">
        <route edges="e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351"/>
    </vehicle>
    <vehicle id="car3092" type="car_passenger" depart="75096.00">
        <route edges="-e254 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3093" type="car_passenger" depart="75114.00">
        <route edges="-e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23"/>
    </vehicle>
    <vehicle id="car3094" type="car_passenger" depart="75132.00">
        <route edges="e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car3095" type="car_passenger" depart="75150.00">
        <route edges="e177 -e169 e168 e352 e337 e332 e187 e357 -e150 e149 e140"/>
    </vehicle>
    <vehicle id="car3096" type="car_passenger" depart="75168.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car3097" type="car_passenger" depart="75186.00">
        <route edges="e29 e31 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car3098" type="car_passenger" depart="75204.00">
        <route edges="-e136 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39"/>
    </vehicle>
    <vehicle id="car3099" type="car_passenger" depart="75222.00">
        <route edges="-e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car3100" type="car_passenger" depart="75240.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146"/>
    </vehicle>
    <vehicle id="car3101" type="car_passenger" depart="75258.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car3102" type="car_passenger" depart="75276.00">
        <route edges="e80 e81 e343 e10 e12 e97 e101 e102 e104 e105"/>
    </vehicle>
    <vehicle id="car3103" type="car_passenger" depart="75294.00">
        <route edges="e155"/>
    </vehicle>
    <vehicle id="car3104" type="car_passenger" depart="75312.00">
        <route edges="e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car3105" type="car_passenger" depart="75330.00">
        <route edges="e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3106" type="car_passenger" depart="75348.00">
        <route edges="e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e305"/>
    </vehicle>
    <vehicle id="car3107" type="car_passenger" depart="75366.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car3108" type="car_passenger" depart="75384.00">
        <route edges="e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146"/>
    </vehicle>
    <vehicle id="car3109" type="car_passenger" depart="75402.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car3110" type="car_passenger" depart="75420.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car3111" type="car_passenger" depart="75438.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332"/>
    </vehicle>
    <vehicle id="car3112" type="car_passenger" depart="75456.00">
        <route edges="e158 e355 e159 e331 e336 e169 e176 -e64 e63"/>
    </vehicle>
    <vehicle id="car3113" type="car_passenger" depart="75474.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e69"/>
    </vehicle>
    <vehicle id="car3114" type="car_passenger" depart="75492.00">
        <route edges="e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3115" type="car_passenger" depart="75510.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car3116" type="car_passenger" depart="75528.00">
        <route edges="e113 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3117" type="car_passenger" depart="75546.00">
        <route edges="-e136 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119 e71"/>
    </vehicle>
    <vehicle id="car3118" type="car_passenger" depart="75564.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car3119" type="car_passenger" depart="75582.00">
        <route edges="e281 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354"/>
    </vehicle>
    <vehicle id="car3120" type="car_passenger" depart="75600.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car3121" type="car_passenger" depart="75618.00">
        <route edges="e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car3122" type="car_passenger" depart="75636.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213"/>
    </vehicle>
    <vehicle id="car3123" type="car_passenger" depart="75654.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car3124" type="car_passenger" depart="75672.00">
        <route edges="e118 e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22"/>
    </vehicle>
    <vehicle id="car3125" type="car_passenger" depart="75690.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car3126" type="car_passenger" depart="75708.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41"/>
    </vehicle>
    <vehicle id="car3127" type="car_passenger" depart="75726.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39"/>
    </vehicle>
    <vehicle id="car3128" type="car_passenger" depart="75744.00">
        <route edges="-e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car3129" type="car_passenger" depart="75762.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car3130" type="car_passenger" depart="75780.00">
        <route edges="e344 e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e28"/>
    </vehicle>
    <vehicle id="car3131" type="car_passenger" depart="75798.00">
        <route edges="e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car3132" type="car_passenger" depart="75816.00">
        <route edges="e357 -e150 e149 -e138 e139"/>
    </vehicle>
    <vehicle id="car3133" type="car_passenger" depart="75834.00">
        <route edges="e182 e183 -e67 e65 e42 e43"/>
    </vehicle>
    <vehicle id="car3134" type="car_passenger" depart="75852.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car3135" type="car_passenger" depart="75870.00">
        <route edges="e218 e256 e363 e191 -e193 e194 e195"/>
    </vehicle>
    <vehicle id="car3136" type="car_passenger" depart="75888.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car3137" type="car_passenger" depart="75906.00">
        <route edges="e123 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car3138" type="car_passenger" depart="75924.00">
        <route edges="e203 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3139" type="car_passenger" depart="75942.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3140" type="car_passenger" depart="75960.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car3141" type="car_passenger" depart="75978.00">
        <route edges="e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229"/>
    </vehicle>
    <vehicle id="car3142" type="car_passenger" depart="75996.00">
        <route edges="e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car3143" type="car_passenger" depart="76014.00">
        <route edges="e120 e125 e72 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car3144" type="car_passenger" depart="76032.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car3145" type="car_passenger" depart="76050.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car3146" type="car_passenger" depart="76068.00">
        <route edges="e63 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car3147" type="car_passenger" depart="76086.00">
        <route edges="-e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car3148" type="car_passenger" depart="76104.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e45 e60 e64 e177"/>
    </vehicle>
    <vehicle id="car3149" type="car_passenger" depart="76122.00">
        <route edges="e27 e175 e30 e74 e75 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car3150" type="car_passenger" depart="76140.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car3151" type="car_passenger" depart="76158.00">
        <route edges="e334 e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3152" type="car_passenger" depart="76176.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324"/>
    </vehicle>
    <vehicle id="car3153" type="car_passenger" depart="76194.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car3154" type="car_passenger" depart="76212.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car3155" type="car_passenger" depart="76230.00">
        <route edges="e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car3156" type="car_passenger" depart="76248.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car3157" type="car_passenger" depart="76266.00">
        <route edges="e94 e95 e97 e101"/>
    </vehicle>
    <vehicle id="car3158" type="car_passenger" depart="76284.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car3159" type="car_passenger" depart="76302.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161"/>
    </vehicle>
    <vehicle id="car3160" type="car_passenger" depart="76320.00">
        <route edges="e20 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car3161" type="car_passenger" depart="76338.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car3162" type="car_passenger" depart="76356.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car3163" type="car_passenger" depart="76374.00">
        <route edges="-e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 e140 e141"/>
    </vehicle>
    <vehicle id="car3164" type="car_passenger" depart="76392.00">
        <route edges="e319 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car3165" type="car_passenger" depart="76410.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3166" type="car_passenger" depart="76428.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car3167" type="car_passenger" depart="76446.00">
        <route edges="e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car3168" type="car_passenger" depart="76464.00">
        <route edges="e90 e328 e7 e9 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car3169" type="car_passenger" depart="76482.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e21 e22 e98"/>
    </vehicle>
    <vehicle id="car3170" type="car_passenger" depart="76500.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253"/>
    </vehicle>
    <vehicle id="car3171" type="car_passenger" depart="76518.00">
        <route edges="e156 -e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car3172" type="car_passenger" depart="76536.00">
        <route edges="e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car3173" type="car_passenger" depart="76554.00">
        <route edges="e204 e205 e207"/>
    </vehicle>
    <vehicle id="car3174" type="car_passenger" depart="76572.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car3175" type="car_passenger" depart="76590.00">
        <route edges="e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car3176" type="car_passenger" depart="76608.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car3177" type="car_passenger" depart="76626.00">
        <route edges="-e67 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car3178" type="car_passenger" depart="76644.00">
        <route edges="e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car3179" type="car_passenger" depart="76662.00">
        <route edges="-e191 e192 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3180" type="car_passenger" depart="76680.00">
        <route edges="e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car3181" type="car_passenger" depart="76698.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car3182" type="car_passenger" depart="76716.00">
        <route edges="-e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car3183" type="car_passenger" depart="76734.00">
        <route edges="e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car3184" type="car_passenger" depart="76752.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3185" type="car_passenger" depart="76770.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car3186" type="car_passenger" depart="76788.00">
        <route edges="-e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142"/>
    </vehicle>
    <vehicle id="car3187" type="car_passenger" depart="76806.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car3188" type="car_passenger" depart="76824.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car3189" type="car_passenger" depart="76842.00">
        <route edges="e134 -e132 e133 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3190" type="car_passenger" depart="76860.00">
        <route edges="e131 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3191" type="car_passenger" depart="76878.00">
        <route edges="e363 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car3192" type="car_passenger" depart="76896.00">
        <route edges="e216 e353 e347 e214"/>
    </vehicle>
    <vehicle id="car3193" type="car_passenger" depart="76914.00">
        <route edges="e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car3194" type="car_passenger" depart="76932.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car3195" type="car_passenger" depart="76950.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201 -e197 e198"/>
    </vehicle>
    <vehicle id="car3196" type="car_passenger" depart="76968.00">
        <route edges="e118 e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car3197" type="car_passenger" depart="76986.00">
        <route edges="e33 -e102 -e101 -e97 -e12 e11 e14 e19 -e21 e22 e98 -e28"/>
    </vehicle>
    <vehicle id="car3198" type="car_passenger" depart="77004.00">
        <route edges="e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car3199" type="car_passenger" depart="77022.00">
        <route edges="e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car3200" type="car_passenger" depart="77040.00">
        <route edges="e29 e31 e32 e35 e125 e72 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car3201" type="car_passenger" depart="77058.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car3202" type="car_passenger" depart="77076.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3203" type="car_passenger" depart="77094.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3204" type="car_passenger" depart="77112.00">
        <route edges="-e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car3205" type="car_passenger" depart="77130.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car3206" type="car_passenger" depart="77148.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car3207" type="car_passenger" depart="77166.00">
        <route edges="e156 -e153 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e334 e253"/>
    </vehicle>
    <vehicle id="car3208" type="car_passenger" depart="77184.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264"/>
    </vehicle>
    <vehicle id="car3209" type="car_passenger" depart="77202.00">
        <route edges="e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car3210" type="car_passenger" depart="77220.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car3211" type="car_passenger" depart="77238.00">
        <route edges="e324 e338 e163 e165 e197 e199 e200 e350 e346 e354 -e210"/>
    </vehicle>
    <vehicle id="car3212" type="car_passenger" depart="77256.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car3213" type="car_passenger" depart="77274.00">
        <route edges="e348 -e270 e271"/>
    </vehicle>
    <vehicle id="car3214" type="car_passenger" depart="77292.00">
        <route edges="e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3215" type="car_passenger" depart="77310.00">
        <route edges="e120 e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car3216" type="car_passenger" depart="77328.00">
        <route edges="e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car3217" type="car_passenger" depart="77346.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58"/>
    </vehicle>
    <vehicle id="car3218" type="car_passenger" depart="77364.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car3219" type="car_passenger" depart="77382.00">
        <route edges="e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345"/>
    </vehicle>
    <vehicle id="car3220" type="car_passenger" depart="77400.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car3221" type="car_passenger" depart="77418.00">
        <route edges="e23 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car3222" type="car_passenger" depart="77436.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car3223" type="car_passenger" depart="77454.00">
        <route edges="e319 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car3224" type="car_passenger" depart="77472.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3225" type="car_passenger" depart="77490.00">
        <route edges="e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car3226" type="car_passenger" depart="77508.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car3227" type="car_passenger" depart="77526.00">
        <route edges="e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car3228" type="car_passenger" depart="77544.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car3229" type="car_passenger" depart="77562.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194"/>
    </vehicle>
    <vehicle id="car3230" type="car_passenger" depart="77580.00">
        <route edges="e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175"/>
    </vehicle>
    <vehicle id="car3231" type="car_passenger" depart="77598.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car3232" type="car_passenger" depart="77616.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205"/>
    </vehicle>
    <vehicle id="car3233" type="car_passenger" depart="77634.00">
        <route edges="e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3234" type="car_passenger" depart="77652.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3235" type="car_passenger" depart="77670.00">
        <route edges="e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car3236" type="car_passenger" depart="77688.00">
        <route edges="e358 e352 e335 e341 e160 e162 e338 e163 e165 e197"/>
    </vehicle>
    <vehicle id="car3237" type="car_passenger" depart="77706.00">
        <route edges="e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car3238" type="car_passenger" depart="77724.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car3239" type="car_passenger" depart="77742.00">
        <route edges="e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car3240" type="car_passenger" depart="77760.00">
        <route edges="-e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82"/>
    </vehicle>
    <vehicle id="car3241" type="car_passenger" depart="77778.00">
        <route edges="-e208 e209 -e205 e206 e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car3242" type="car_passenger" depart="77796.00">
        <route edges="e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362"/>
    </vehicle>
    <vehicle id="car3243" type="car_passenger" depart="77814.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3244" type="car_passenger" depart="77832.00">
        <route edges="e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car3245" type="car_passenger" depart="77850.00">
        <route edges="e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car3246" type="car_passenger" depart="77868.00">
        <route edges="e138 e140 e142 e150"/>
    </vehicle>
    <vehicle id="car3247" type="car_passenger" depart="77886.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168"/>
    </vehicle>
    <vehicle id="car3248" type="car_passenger" depart="77904.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car3249" type="car_passenger" depart="77922.00">
        <route edges="e284 e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car3250" type="car_passenger" depart="77940.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229"/>
    </vehicle>
    <vehicle id="car3251" type="car_passenger" depart="77958.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3252" type="car_passenger" depart="77976.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car3253" type="car_passenger" depart="77994.00">
        <route edges="e114 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78"/>
    </vehicle>
    <vehicle id="car3254" type="car_passenger" depart="78012.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car3255" type="car_passenger" depart="78030.00">
        <route edges="e12 -e95 e96 e93 e327 e89"/>
    </vehicle>
    <vehicle id="car3256" type="car_passenger" depart="78048.00">
        <route edges="-e231 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305 e316"/>
    </vehicle>
    <vehicle id="car3257" type="car_passenger" depart="78066.00">
        <route edges="e126 e127 e128 e130 e132"/>
    </vehicle>
    <vehicle id="car3258" type="car_passenger" depart="78084.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car3259" type="car_passenger" depart="78102.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car3260" type="car_passenger" depart="78120.00">
        <route edges="e267 e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120"/>
    </vehicle>
    <vehicle id="car3261" type="car_passenger" depart="78138.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car3262" type="car_passenger" depart="78156.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332 e187 e356 e181"/>
    </vehicle>
    <vehicle id="car3263" type="car_passenger" depart="78174.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3264" type="car_passenger" depart="78192.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car3265" type="car_passenger" depart="78210.00">
        <route edges="e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3266" type="car_passenger" depart="78228.00">
        <route edges="-e180 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car3267" type="car_passenger" depart="78246.00">
        <route edges="e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134"/>
    </vehicle>
    <vehicle id="car3268" type="car_passenger" depart="78264.00">
        <route edges="e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337"/>
    </vehicle>
    <vehicle id="car3269" type="car_passenger" depart="78282.00">
        <route edges="e207 e208 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car3270" type="car_passenger" depart="78300.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11"/>
    </vehicle>
    <vehicle id="car3271" type="car_passenger" depart="78318.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e13 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car3272" type="car_passenger" depart="78336.00">
        <route edges="-e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58"/>
    </vehicle>
    <vehicle id="car3273" type="car_passenger" depart="78354.00">
        <route edges="e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48"/>
    </vehicle>
    <vehicle id="car3274" type="car_passenger" depart="78372.00">
        <route edges="e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car3275" type="car_passenger" depart="78390.00">
        <route edges="e77 e79 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car3276" type="car_passenger" depart="78408.00">
        <route edges="e254 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e62"/>
    </vehicle>
    <vehicle id="car3277" type="car_passenger" depart="78426.00">
        <route edges="-e91 e92 e90 e328 e7 e9 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3278" type="car_passenger" depart="78444.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car3279" type="car_passenger" depart="78462.00">
        <route edges="e152 e157 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
    <vehicle id="car3280" type="car_passenger" depart="78480.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223 -e221 e222"/>
    </vehicle>
    <vehicle id="car3281" type="car_passenger" depart="78498.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3282" type="car_passenger" depart="78516.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car3283" type="car_passenger" depart="78534.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3284" type="car_passenger" depart="78552.00">
        <route edges="-e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3285" type="car_passenger" depart="78570.00">
        <route edges="e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3286" type="car_passenger" depart="78588.00">
        <route edges="e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353"/>
    </vehicle>
    <vehicle id="car3287" type="car_passenger" depart="78606.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car3288" type="car_passenger" depart="78624.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3289" type="car_passenger" depart="78642.00">
        <route edges="-e132 e133 e138 e140 e142 e150 e158 e356 e180 e182 e183 e339"/>
    </vehicle>
    <vehicle id="car3290" type="car_passenger" depart="78660.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car3291" type="car_passenger" depart="78678.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car3292" type="car_passenger" depart="78696.00">
        <route edges="e117 e39 e118"/>
    </vehicle>
    <vehicle id="car3293" type="car_passenger" depart="78714.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81"/>
    </vehicle>
    <vehicle id="car3294" type="car_passenger" depart="78732.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car3295" type="car_passenger" depart="78750.00">
        <route edges="e33 -e102 e103"/>
    </vehicle>
    <vehicle id="car3296" type="car_passenger" depart="78768.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car3297" type="car_passenger" depart="78786.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223"/>
    </vehicle>
    <vehicle id="car3298" type="car_passenger" depart="78804.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3299" type="car_passenger" depart="78822.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366"/>
    </vehicle>
    <vehicle id="car3300" type="car_passenger" depart="78840.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car3301" type="car_passenger" depart="78858.00">
        <route edges="e340 -e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96 e93"/>
    </vehicle>
    <vehicle id="car3302" type="car_passenger" depart="78876.00">
        <route edges="e250 e251 -e304 e306 -e308 -e284"/>
    </vehicle>
    <vehicle id="car3303" type="car_passenger" depart="78894.00">
        <route edges="e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117"/>
    </vehicle>
    <vehicle id="car3304" type="car_passenger" depart="78912.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3305" type="car_passenger" depart="78930.00">
        <route edges="e129 e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car3306" type="car_passenger" depart="78948.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car3307" type="car_passenger" depart="78966.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e305"/>
    </vehicle>
    <vehicle id="car3308" type="car_passenger" depart="78984.00">
        <route edges="e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e305"/>
    </vehicle>
    <vehicle id="car3309" type="car_passenger" depart="79002.00">
        <route edges="e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car3310" type="car_passenger" depart="79020.00">
        <route edges="-e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3311" type="car_passenger" depart="79038.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car3312" type="car_passenger" depart="79056.00">
        <route edges="e307 e215 e148 e57 -e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car3313" type="car_passenger" depart="79074.00">
        <route edges="e52 e55 e210 e216 e353 e347 e214 e326 e363 e191 e318"/>
    </vehicle>
    <vehicle id="car3314" type="car_passenger" depart="79092.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321"/>
    </vehicle>
    <vehicle id="car3315" type="car_passenger" depart="79110.00">
        <route edges="-e38 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car3316" type="car_passenger" depart="79128.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3317" type="car_passenger" depart="79146.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3318" type="car_passenger" depart="79164.00">
        <route edges="e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car3319" type="car_passenger" depart="79182.00">
        <route edges="e99 e330 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138"/>
    </vehicle>
    <vehicle id="car3320" type="car_passenger" depart="79200.00">
        <route edges="e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246"/>
    </vehicle>
    <vehicle id="car3321" type="car_passenger" depart="79218.00">
        <route edges="e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car3322" type="car_passenger" depart="79236.00">
        <route edges="e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e366"/>
    </vehicle>
    <vehicle id="car3323" type="car_passenger" depart="79254.00">
        <route edges="e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152"/>
    </vehicle>
    <vehicle id="car3324" type="car_passenger" depart="79272.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car3325" type="car_passenger" depart="79290.00">
        <route edges="e249 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220"/>
    </vehicle>
    <vehicle id="car3326" type="car_passenger" depart="79308.00">
        <route edges="e78 e123 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car3327" type="car_passenger" depart="79326.00">
        <route edges="e113 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car3328" type="car_passenger" depart="79344.00">
        <route edges="-e109 e110 -e38 e37 e320 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car3329" type="car_passenger" depart="79362.00">
        <route edges="-e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car3330" type="car_passenger" depart="79380.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e160"/>
    </vehicle>
    <vehicle id="car3331" type="car_passenger" depart="79398.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e141 e143"/>
    </vehicle>
    <vehicle id="car3332" type="car_passenger" depart="79416.00">
        <route edges="e340 -e67 e66 e70 e147 -e144 e145 -e141 e142"/>
    </vehicle>
    <vehicle id="car3333" type="car_passenger" depart="79434.00">
        <route edges="-e231 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car3334" type="car_passenger" depart="79452.00">
        <route edges="e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car3335" type="car_passenger" depart="79470.00">
        <route edges="e181 e159 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car3336" type="car_passenger" depart="79488.00">
        <route edges="-e285 -e231 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78"/>
    </vehicle>
    <vehicle id="car3337" type="car_passenger" depart="79506.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car3338" type="car_passenger" depart="79524.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car3339" type="car_passenger" depart="79542.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car3340" type="car_passenger" depart="79560.00">
        <route edges="-e299 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car3341" type="car_passenger" depart="79578.00">
        <route edges="e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3342" type="car_passenger" depart="79596.00">
        <route edges="e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car3343" type="car_passenger" depart="79614.00">
        <route edges="e223 e224 e226 e250 e251 -e300 e299"/>
    </vehicle>
    <vehicle id="car3344" type="car_passenger" depart="79632.00">
        <route edges="e217 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car3345" type="car_passenger" depart="79650.00">
        <route edges="e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car3346" type="car_passenger" depart="79668.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e367"/>
    </vehicle>
    <vehicle id="car3347" type="car_passenger" depart="79686.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344"/>
    </vehicle>
    <vehicle id="car3348" type="car_passenger" depart="79704.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car3349" type="car_passenger" depart="79722.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 e318"/>
    </vehicle>
    <vehicle id="car3350" type="car_passenger" depart="79740.00">
        <route edges="e209 -e205 e206 e203 e353"/>
    </vehicle>
    <vehicle id="car3351" type="car_passenger" depart="79758.00">
        <route edges="-e284 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car3352" type="car_passenger" depart="79776.00">
        <route edges="-e136 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car3353" type="car_passenger" depart="79794.00">
        <route edges="-e205 e206 e203 e353 e347 e214 -e189 e188"/>
    </vehicle>
    <vehicle id="car3354" type="car_passenger" depart="79812.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car3355" type="car_passenger" depart="79830.00">
        <route edges="-e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e325"/>
    </vehicle>
    <vehicle id="car3356" type="car_passenger" depart="79848.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car3357" type="car_passenger" depart="79866.00">
        <route edges="-e304 e306 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3358" type="car_passenger" depart="79884.00">
        <route edges="-e205 e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car3359" type="car_passenger" depart="79902.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e62"/>
    </vehicle>
    <vehicle id="car3360" type="car_passenger" depart="79920.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 -e211"/>
    </vehicle>
    <vehicle id="car3361" type="car_passenger" depart="79938.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car3362" type="car_passenger" depart="79956.00">
        <route edges="e255 e333 -e308 -e284"/>
    </vehicle>
    <vehicle id="car3363" type="car_passenger" depart="79974.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car3364" type="car_passenger" depart="79992.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car3365" type="car_passenger" depart="80010.00">
        <route edges="-e169 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216"/>
    </vehicle>
    <vehicle id="car3366" type="car_passenger" depart="80028.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136"/>
    </vehicle>
    <vehicle id="car3367" type="car_passenger" depart="80046.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158"/>
    </vehicle>
    <vehicle id="car3368" type="car_passenger" depart="80064.00">
        <route edges="-e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3369" type="car_passenger" depart="80082.00">
        <route edges="e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47"/>
    </vehicle>
    <vehicle id="car3370" type="car_passenger" depart="80100.00">
        <route edges="e129 e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car3371" type="car_passenger" depart="80118.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52"/>
    </vehicle>
    <vehicle id="car3372" type="car_passenger" depart="80136.00">
        <route edges="-e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car3373" type="car_passenger" depart="80154.00">
        <route edges="e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147"/>
    </vehicle>
    <vehicle id="car3374" type="car_passenger" depart="80172.00">
        <route edges="e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135"/>
    </vehicle>
    <vehicle id="car3375" type="car_passenger" depart="80190.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e79"/>
    </vehicle>
    <vehicle id="car3376" type="car_passenger" depart="80208.00">
        <route edges="e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car3377" type="car_passenger" depart="80226.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e321"/>
    </vehicle>
    <vehicle id="car3378" type="car_passenger" depart="80244.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car3379" type="car_passenger" depart="80262.00">
        <route edges="e6 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car3380" type="car_passenger" depart="80280.00">
        <route edges="e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169"/>
    </vehicle>
    <vehicle id="car3381" type="car_passenger" depart="80298.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car3382" type="car_passenger" depart="80316.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e337 e332 e186"/>
    </vehicle>
    <vehicle id="car3383" type="car_passenger" depart="80334.00">
        <route edges="e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car3384" type="car_passenger" depart="80352.00">
        <route edges="e127 e128 e130 e133 e138 e140 e142 e150 e158 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car3385" type="car_passenger" depart="80370.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car3386" type="car_passenger" depart="80388.00">
        <route edges="e134 -e132 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e345"/>
    </vehicle>
    <vehicle id="car3387" type="car_passenger" depart="80406.00">
        <route edges="-e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car3388" type="car_passenger" depart="80424.00">
        <route edges="e71 e115 e321 e120 e125 e73 e31 e33 -e102"/>
    </vehicle>
    <vehicle id="car3389" type="car_passenger" depart="80442.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365 e330"/>
    </vehicle>
    <vehicle id="car3390" type="car_passenger" depart="80460.00">
        <route edges="e217 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70"/>
    </vehicle>
    <vehicle id="car3391" type="car_passenger" depart="80478.00">
        <route edges="e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260"/>
    </vehicle>
    <vehicle id="car3392" type="car_passenger" depart="80496.00">
        <route edges="e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car3393" type="car_passenger" depart="80514.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car3394" type="car_passenger" depart="80532.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290"/>
    </vehicle>
    <vehicle id="car3395" type="car_passenger" depart="80550.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car3396" type="car_passenger" depart="80568.00">
        <route edges="e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car3397" type="car_passenger" depart="80586.00">
        <route edges="e283 -e333 -e280 e279"/>
    </vehicle>
    <vehicle id="car3398" type="car_passenger" depart="80604.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car3399" type="car_passenger" depart="80622.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car3400" type="car_passenger" depart="80640.00">
        <route edges="e334 e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car3401" type="car_passenger" depart="80658.00">
        <route edges="e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e236 e239"/>
    </vehicle>
    <vehicle id="car3402" type="car_passenger" depart="80676.00">
        <route edges="-e189 e188 e190 e364 e217 e219 e333 -e317 -e254"/>
    </vehicle>
    <vehicle id="car3403" type="car_passenger" depart="80694.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3404" type="car_passenger" depart="80712.00">
        <route edges="e90 e328 e7 e9 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car3405" type="car_passenger" depart="80730.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346"/>
    </vehicle>
    <vehicle id="car3406" type="car_passenger" depart="80748.00">
        <route edges="e329 e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313"/>
    </vehicle>
    <vehicle id="car3407" type="car_passenger" depart="80766.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3408" type="car_passenger" depart="80784.00">
        <route edges="-e183 e184 -e180 e181 e159 e331 e335 e342 e167"/>
    </vehicle>
    <vehicle id="car3409" type="car_passenger" depart="80802.00">
        <route edges="e328"/>
    </vehicle>
    <vehicle id="car3410" type="car_passenger" depart="80820.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243 e310"/>
    </vehicle>
    <vehicle id="car3411" type="car_passenger" depart="80838.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car3412" type="car_passenger" depart="80856.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360"/>
    </vehicle>
    <vehicle id="car3413" type="car_passenger" depart="80874.00">
        <route edges="e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3414" type="car_passenger" depart="80892.00">
        <route edges="e283 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287"/>
    </vehicle>
    <vehicle id="car3415" type="car_passenger" depart="80910.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124"/>
    </vehicle>
    <vehicle id="car3416" type="car_passenger" depart="80928.00">
        <route edges="e76 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car3417" type="car_passenger" depart="80946.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car3418" type="car_passenger" depart="80964.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car3419" type="car_passenger" depart="80982.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car3420" type="car_passenger" depart="81000.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car3421" type="car_passenger" depart="81018.00">
        <route edges="-e12 e11 e14 e19 -e23"/>
    </vehicle>
    <vehicle id="car3422" type="car_passenger" depart="81036.00">
        <route edges="e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162"/>
    </vehicle>
    <vehicle id="car3423" type="car_passenger" depart="81054.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car3424" type="car_passenger" depart="81072.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 e338 e163 e165 e197 e199"/>
    </vehicle>
    <vehicle id="car3425" type="car_passenger" depart="81090.00">
        <route edges="e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3426" type="car_passenger" depart="81108.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346"/>
    </vehicle>
    <vehicle id="car3427" type="car_passenger" depart="81126.00">
        <route edges="e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5"/>
    </vehicle>
    <vehicle id="car3428" type="car_passenger" depart="81144.00">
        <route edges="e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3429" type="car_passenger" depart="81162.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car3430" type="car_passenger" depart="81180.00">
        <route edges="e248 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304"/>
    </vehicle>
    <vehicle id="car3431" type="car_passenger" depart="81198.00">
        <route edges="e85 e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car3432" type="car_passenger" depart="81216.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84"/>
    </vehicle>
    <vehicle id="car3433" type="car_passenger" depart="81234.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281 e282 e284"/>
    </vehicle>
    <vehicle id="car3434" type="car_passenger" depart="81252.00">
        <route edges="-e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141"/>
    </vehicle>
    <vehicle id="car3435" type="car_passenger" depart="81270.00">
        <route edges="-e288 -e287 -e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263"/>
    </vehicle>
    <vehicle id="car3436" type="car_passenger" depart="81288.00">
        <route edges="e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46"/>
    </vehicle>
    <vehicle id="car3437" type="car_passenger" depart="81306.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e169 e176 -e64"/>
    </vehicle>
    <vehicle id="car3438" type="car_passenger" depart="81324.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car3439" type="car_passenger" depart="81342.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120"/>
    </vehicle>
    <vehicle id="car3440" type="car_passenger" depart="81360.00">
        <route edges="e272 -e276 -e275 e273"/>
    </vehicle>
    <vehicle id="car3441" type="car_passenger" depart="81378.00">
        <route edges="-e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3442" type="car_passenger" depart="81396.00">
        <route edges="-e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341"/>
    </vehicle>
    <vehicle id="car3443" type="car_passenger" depart="81414.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117"/>
    </vehicle>
    <vehicle id="car3444" type="car_passenger" depart="81432.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car3445" type="car_passenger" depart="81450.00">
        <route edges="e218 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car3446" type="car_passenger" depart="81468.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3447" type="car_passenger" depart="81486.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240"/>
    </vehicle>
    <vehicle id="car3448" type="car_passenger" depart="81504.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car3449" type="car_passenger" depart="81522.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car3450" type="car_passenger" depart="81540.00">
        <route edges="e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car3451" type="car_passenger" depart="81558.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car3452" type="car_passenger" depart="81576.00">
        <route edges="e94 e95 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130"/>
    </vehicle>
    <vehicle id="car3453" type="car_passenger" depart="81594.00">
        <route edges="e144 e146 -e70 e68 e41 e42 e43 e45 e60 e63 e67 -e183 e184"/>
    </vehicle>
    <vehicle id="car3454" type="car_passenger" depart="81612.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car3455" type="car_passenger" depart="81630.00">
        <route edges="-e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car3456" type="car_passenger" depart="81648.00">
        <route edges="-e98 e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car3457" type="car_passenger" depart="81666.00">
        <route edges="e358 e352 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car3458" type="car_passenger" depart="81684.00">
        <route edges="e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car3459" type="car_passenger" depart="81702.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3460" type="car_passenger" depart="81720.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350"/>
    </vehicle>
    <vehicle id="car3461" type="car_passenger" depart="81738.00">
        <route edges="e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car3462" type="car_passenger" depart="81756.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150"/>
    </vehicle>
    <vehicle id="car3463" type="car_passenger" depart="81774.00">
        <route edges="e334 e254 e317 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3464" type="car_passenger" depart="81792.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e180 e182 e183 -e67"/>
    </vehicle>
    <vehicle id="car3465" type="car_passenger" depart="81810.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325"/>
    </vehicle>
    <vehicle id="car3466" type="car_passenger" depart="81828.00">
        <route edges="e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335"/>
    </vehicle>
    <vehicle id="car3467" type="car_passenger" depart="81846.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 -e102 e103 e107"/>
    </vehicle>
    <vehicle id="car3468" type="car_passenger" depart="81864.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 e1"/>
    </vehicle>
    <vehicle id="car3469" type="car_passenger" depart="81882.00">
        <route edges="e112 -e109 e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car3470" type="car_passenger" depart="81900.00">
        <route edges="e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car3471" type="car_passenger" depart="81918.00">
        <route edges="e81 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136"/>
    </vehicle>
    <vehicle id="car3472" type="car_passenger" depart="81936.00">
        <route edges="e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242"/>
    </vehicle>
    <vehicle id="car3473" type="car_passenger" depart="81954.00">
        <route edges="e317 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3474" type="car_passenger" depart="81972.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3475" type="car_passenger" depart="81990.00">
        <route edges="e151 e154 -e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car3476" type="car_passenger" depart="82008.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car3477" type="car_passenger" depart="82026.00">
        <route edges="e184 -e180 e181 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e349"/>
    </vehicle>
    <vehicle id="car3478" type="car_passenger" depart="82044.00">
        <route edges="e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car3479" type="car_passenger" depart="82062.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e243"/>
    </vehicle>
    <vehicle id="car3480" type="car_passenger" depart="82080.00">
        <route edges="e202 e350 e346 e354 -e210 -e55 -e52 e53 -e49 e50"/>
    </vehicle>
    <vehicle id="car3481" type="car_passenger" depart="82098.00">
        <route edges="e184 -e180 e181 e159 e331 e336 e169 e176"/>
    </vehicle>
    <vehicle id="car3482" type="car_passenger" depart="82116.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3483" type="car_passenger" depart="82134.00">
        <route edges="e352 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car3484" type="car_passenger" depart="82152.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e65"/>
    </vehicle>
    <vehicle id="car3485" type="car_passenger" depart="82170.00">
        <route edges="-e189 e188 e190 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3486" type="car_passenger" depart="82188.00">
        <route edges="-e102 -e101 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car3487" type="car_passenger" depart="82206.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car3488" type="car_passenger" depart="82224.00">
        <route edges="-e17 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196"/>
    </vehicle>
    <vehicle id="car3489" type="car_passenger" depart="82242.00">
        <route edges="e190 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3490" type="car_passenger" depart="82260.00">
        <route edges="e31 e32 e35 e125 e72 e74 e75 e77 e78 e123"/>
    </vehicle>
    <vehicle id="car3491" type="car_passenger" depart="82278.00">
        <route edges="e15 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car3492" type="car_passenger" depart="82296.00">
        <route edges="-e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car3493" type="car_passenger" depart="82314.00">
        <route edges="e319 -e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car3494" type="car_passenger" depart="82332.00">
        <route edges="e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car3495" type="car_passenger" depart="82350.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e336 e169"/>
    </vehicle>
    <vehicle id="car3496" type="car_passenger" depart="82368.00">
        <route edges="e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car3497" type="car_passenger" depart="82386.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e218"/>
    </vehicle>
    <vehicle id="car3498" type="car_passenger" depart="82404.00">
        <route edges="e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car3499" type="car_passenger" depart="82422.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3500" type="car_passenger" depart="82440.00">
        <route edges="e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car3501" type="car_passenger" depart="82458.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4"/>
    </vehicle>
    <vehicle id="car3502" type="car_passenger" depart="82476.00">
        <route edges="-e130 e131 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car3503" type="car_passenger" depart="82494.00">
        <route edges="e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6"/>
    </vehicle>
    <vehicle id="car3504" type="car_passenger" depart="82512.00">
        <route edges="e179 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55"/>
    </vehicle>
    <vehicle id="car3505" type="car_passenger" depart="82530.00">
        <route edges="e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3506" type="car_passenger" depart="82548.00">
        <route edges="-e38 e37 e321 e120 e125 e73 e31"/>
    </vehicle>
    <vehicle id="car3507" type="car_passenger" depart="82566.00">
        <route edges="-e279 e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car3508" type="car_passenger" depart="82584.00">
        <route edges="e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car3509" type="car_passenger" depart="82602.00">
        <route edges="-e67 e65 e42 e43 e45 e61 e185 -e172"/>
    </vehicle>
    <vehicle id="car3510" type="car_passenger" depart="82620.00">
        <route edges="e305 e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car3511" type="car_passenger" depart="82638.00">
        <route edges="e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40 e359"/>
    </vehicle>
    <vehicle id="car3512" type="car_passenger" depart="82656.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car3513" type="car_passenger" depart="82674.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3514" type="car_passenger" depart="82692.00">
        <route edges="e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car3515" type="car_passenger" depart="82710.00">
        <route edges="e186 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200"/>
    </vehicle>
    <vehicle id="car3516" type="car_passenger" depart="82728.00">
        <route edges="e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e54 e56"/>
    </vehicle>
    <vehicle id="car3517" type="car_passenger" depart="82746.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301 e302"/>
    </vehicle>
    <vehicle id="car3518" type="car_passenger" depart="82764.00">
        <route edges="e178 e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209"/>
    </vehicle>
    <vehicle id="car3519" type="car_passenger" depart="82782.00">
        <route edges="e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3520" type="car_passenger" depart="82800.00">
        <route edges="e308 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61"/>
    </vehicle>
    <vehicle id="car3521" type="car_passenger" depart="82818.00">
        <route edges="e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car3522" type="car_passenger" depart="82836.00">
        <route edges="e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car3523" type="car_passenger" depart="82854.00">
        <route edges="e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3524" type="car_passenger" depart="82872.00">
        <route edges="e357 -e150 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car3525" type="car_passenger" depart="82890.00">
        <route edges="e41 e42 e43 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85 e86"/>
    </vehicle>
    <vehicle id="car3526" type="car_passenger" depart="82908.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267"/>
    </vehicle>
    <vehicle id="car3527" type="car_passenger" depart="82926.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car3528" type="car_passenger" depart="82944.00">
        <route edges="e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car3529" type="car_passenger" depart="82962.00">
        <route edges="-e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175"/>
    </vehicle>
    <vehicle id="car3530" type="car_passenger" depart="82980.00">
        <route edges="e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3531" type="car_passenger" depart="82998.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190"/>
    </vehicle>
    <vehicle id="car3532" type="car_passenger" depart="83016.00">
        <route edges="e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224"/>
    </vehicle>
    <vehicle id="car3533" type="car_passenger" depart="83034.00">
        <route edges="e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e246 e248"/>
    </vehicle>
    <vehicle id="car3534" type="car_passenger" depart="83052.00">
        <route edges="e340 -e67 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363"/>
    </vehicle>
    <vehicle id="car3535" type="car_passenger" depart="83070.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e342 e167"/>
    </vehicle>
    <vehicle id="car3536" type="car_passenger" depart="83088.00">
        <route edges="-e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3537" type="car_passenger" depart="83106.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car3538" type="car_passenger" depart="83124.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e365 e330"/>
    </vehicle>
    <vehicle id="car3539" type="car_passenger" depart="83142.00">
        <route edges="e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car3540" type="car_passenger" depart="83160.00">
        <route edges="-e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car3541" type="car_passenger" depart="83178.00">
        <route edges="-e169 e168 e352 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car3542" type="car_passenger" depart="83196.00">
        <route edges="e237 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car3543" type="car_passenger" depart="83214.00">
        <route edges="e22 e98 -e28 e27 e175 e29 e31 e32 e34 e36 e38 e108 e109"/>
    </vehicle>
    <vehicle id="car3544" type="car_passenger" depart="83232.00">
        <route edges="e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3545" type="car_passenger" depart="83250.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3546" type="car_passenger" depart="83268.00">
        <route edges="e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car3547" type="car_passenger" depart="83286.00">
        <route edges="e135 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car3548" type="car_passenger" depart="83304.00">
        <route edges="e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3549" type="car_passenger" depart="83322.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e222"/>
    </vehicle>
    <vehicle id="car3550" type="car_passenger" depart="83340.00">
        <route edges="e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car3551" type="car_passenger" depart="83358.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163"/>
    </vehicle>
    <vehicle id="car3552" type="car_passenger" depart="83376.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3553" type="car_passenger" depart="83394.00">
        <route edges="e136 e138 e140 e141 e143 e144 e146 -e70 e69"/>
    </vehicle>
    <vehicle id="car3554" type="car_passenger" depart="83412.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car3555" type="car_passenger" depart="83430.00">
        <route edges="e21 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e60 e63 e66"/>
    </vehicle>
    <vehicle id="car3556" type="car_passenger" depart="83448.00">
        <route edges="e72 e74 e75 e77 e79 e175 e29 e31 e32 e34 e36 e38 e108 e109 e111"/>
    </vehicle>
    <vehicle id="car3557" type="car_passenger" depart="83466.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312"/>
    </vehicle>
    <vehicle id="car3558" type="car_passenger" depart="83484.00">
        <route edges="-e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e320"/>
    </vehicle>
    <vehicle id="car3559" type="car_passenger" depart="83502.00">
        <route edges="e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car3560" type="car_passenger" depart="83520.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e299"/>
    </vehicle>
    <vehicle id="car3561" type="car_passenger" depart="83538.00">
        <route edges="e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car3562" type="car_passenger" depart="83556.00">
        <route edges="-e229 -e227 e228 -e223 -e221 e222"/>
    </vehicle>
    <vehicle id="car3563" type="car_passenger" depart="83574.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291"/>
    </vehicle>
    <vehicle id="car3564" type="car_passenger" depart="83592.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car3565" type="car_passenger" depart="83610.00">
        <route edges="e213 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car3566" type="car_passenger" depart="83628.00">
        <route edges="e251 -e300"/>
    </vehicle>
    <vehicle id="car3567" type="car_passenger" depart="83646.00">
        <route edges="-e46 e47 -e58 e59 -e44 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car3568" type="car_passenger" depart="83664.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3569" type="car_passenger" depart="83682.00">
        <route edges="e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car3570" type="car_passenger" depart="83700.00">
        <route edges="-e136 e137 -e154 -e151 e152 e157 e77 e78 e123 e124 e28 -e98"/>
    </vehicle>
    <vehicle id="car3571" type="car_passenger" depart="83718.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3572" type="car_passenger" depart="83736.00">
        <route edges="e211 -e324 -e195 e196 e193 e318"/>
    </vehicle>
    <vehicle id="car3573" type="car_passenger" depart="83754.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49"/>
    </vehicle>
    <vehicle id="car3574" type="car_passenger" depart="83772.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172"/>
    </vehicle>
    <vehicle id="car3575" type="car_passenger" depart="83790.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e70 e147 -e144 e145"/>
    </vehicle>
    <vehicle id="car3576" type="car_passenger" depart="83808.00">
        <route edges="e94 e95 -e12 e11 e13 e81 -e15"/>
    </vehicle>
    <vehicle id="car3577" type="car_passenger" depart="83826.00">
        <route edges="e280 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car3578" type="car_passenger" depart="83844.00">
        <route edges="e59 -e44 e45 e61 e185 -e172 e173 e170 e358 e352 e335 e341 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3579" type="car_passenger" depart="83862.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car3580" type="car_passenger" depart="83880.00">
        <route edges="e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e281 e282"/>
    </vehicle>
    <vehicle id="car3581" type="car_passenger" depart="83898.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3582" type="car_passenger" depart="83916.00">
        <route edges="e323 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300 e298"/>
    </vehicle>
    <vehicle id="car3583" type="car_passenger" depart="83934.00">
        <route edges="e125 e73 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car3584" type="car_passenger" depart="83952.00">
        <route edges="e268 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58"/>
    </vehicle>
    <vehicle id="car3585" type="car_passenger" depart="83970.00">
        <route edges="e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250 e252"/>
    </vehicle>
    <vehicle id="car3586" type="car_passenger" depart="83988.00">
        <route edges="e0 e1 e2 e4"/>
    </vehicle>
    <vehicle id="car3587" type="car_passenger" depart="84006.00">
        <route edges="e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280"/>
    </vehicle>
    <vehicle id="car3588" type="car_passenger" depart="84024.00">
        <route edges="e361 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e363 e191 -e193"/>
    </vehicle>
    <vehicle id="car3589" type="car_passenger" depart="84042.00">
        <route edges="e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car3590" type="car_passenger" depart="84060.00">
        <route edges="-e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3591" type="car_passenger" depart="84078.00">
        <route edges="e169 e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e32"/>
    </vehicle>
    <vehicle id="car3592" type="car_passenger" depart="84096.00">
        <route edges="-e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e123 e124 e27"/>
    </vehicle>
    <vehicle id="car3593" type="car_passenger" depart="84114.00">
        <route edges="-e191 e192 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car3594" type="car_passenger" depart="84132.00">
        <route edges="-e141 e142 e150 e158 e356 e180 e182 e183"/>
    </vehicle>
    <vehicle id="car3595" type="car_passenger" depart="84150.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car3596" type="car_passenger" depart="84168.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car3597" type="car_passenger" depart="84186.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345"/>
    </vehicle>
    <vehicle id="car3598" type="car_passenger" depart="84204.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3599" type="car_passenger" depart="84222.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226"/>
    </vehicle>
    <vehicle id="car3600" type="car_passenger" depart="84240.00">
        <route edges="e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e317"/>
    </vehicle>
    <vehicle id="car3601" type="car_passenger" depart="84258.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e45 e60 e63 e67 -e183 e184 -e180"/>
    </vehicle>
    <vehicle id="car3602" type="car_passenger" depart="84276.00">
        <route edges="e145 -e141 e142 e150 e158 e355 e159 e331 e336"/>
    </vehicle>
    <vehicle id="car3603" type="car_passenger" depart="84294.00">
        <route edges="e199 e200 e350 e347 e214 e326 e364 e217 e219"/>
    </vehicle>
    <vehicle id="car3604" type="car_passenger" depart="84312.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e304 e306 -e317"/>
    </vehicle>
    <vehicle id="car3605" type="car_passenger" depart="84330.00">
        <route edges="e304 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car3606" type="car_passenger" depart="84348.00">
        <route edges="e307 e215 e148 e57 -e54 e55 e210 e216 e353 e347 e214 e326 e364 e218 e257"/>
    </vehicle>
    <vehicle id="car3607" type="car_passenger" depart="84366.00">
        <route edges="-e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car3608" type="car_passenger" depart="84384.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car3609" type="car_passenger" depart="84402.00">
        <route edges="-e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188"/>
    </vehicle>
    <vehicle id="car3610" type="car_passenger" depart="84420.00">
        <route edges="e336 e169 e176 -e64 e63 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car3611" type="car_passenger" depart="84438.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car3612" type="car_passenger" depart="84456.00">
        <route edges="-e54 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car3613" type="car_passenger" depart="84474.00">
        <route edges="e284 e308 -e333 -e219 e220 e256 e363 e192"/>
    </vehicle>
    <vehicle id="car3614" type="car_passenger" depart="84492.00">
        <route edges="e150 e158 e355 e159 e331 e336 e168 e351 -e170 e171 e172 e174 -e61 -e45"/>
    </vehicle>
    <vehicle id="car3615" type="car_passenger" depart="84510.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e226 e250"/>
    </vehicle>
    <vehicle id="car3616" type="car_passenger" depart="84528.00">
        <route edges="-e299 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74"/>
    </vehicle>
    <vehicle id="car3617" type="car_passenger" depart="84546.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77"/>
    </vehicle>
    <vehicle id="car3618" type="car_passenger" depart="84564.00">
        <route edges="e5 e7 e9 e82 e84 e2 e4 e88"/>
    </vehicle>
    <vehicle id="car3619" type="car_passenger" depart="84582.00">
        <route edges="e30 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car3620" type="car_passenger" depart="84600.00">
        <route edges="-e134 e135 e136 e138 e140"/>
    </vehicle>
    <vehicle id="car3621" type="car_passenger" depart="84618.00">
        <route edges="e211 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car3622" type="car_passenger" depart="84636.00">
        <route edges="e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45"/>
    </vehicle>
    <vehicle id="car3623" type="car_passenger" depart="84654.00">
        <route edges="-e257 e256 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241"/>
    </vehicle>
    <vehicle id="car3624" type="car_passenger" depart="84672.00">
        <route edges="-e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car3625" type="car_passenger" depart="84690.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3626" type="car_passenger" depart="84708.00">
        <route edges="-e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e345"/>
    </vehicle>
    <vehicle id="car3627" type="car_passenger" depart="84726.00">
        <route edges="e200 e350 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3628" type="car_passenger" depart="84744.00">
        <route edges="e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304"/>
    </vehicle>
    <vehicle id="car3629" type="car_passenger" depart="84762.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125"/>
    </vehicle>
    <vehicle id="car3630" type="car_passenger" depart="84780.00">
        <route edges="e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3631" type="car_passenger" depart="84798.00">
        <route edges="e51 e52 e54"/>
    </vehicle>
    <vehicle id="car3632" type="car_passenger" depart="84816.00">
        <route edges="e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car3633" type="car_passenger" depart="84834.00">
        <route edges="e63 e65 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364"/>
    </vehicle>
    <vehicle id="car3634" type="car_passenger" depart="84852.00">
        <route edges="-e197 e198 e163 e164 e161 e342 e166 e336 e168 e351 -e170 e171 e172 e174 -e61"/>
    </vehicle>
    <vehicle id="car3635" type="car_passenger" depart="84870.00">
        <route edges="e110 -e38 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car3636" type="car_passenger" depart="84888.00">
        <route edges="e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 -e17"/>
    </vehicle>
    <vehicle id="car3637" type="car_passenger" depart="84906.00">
        <route edges="e15 e344 e82 e84 e2 e3 e6 e327 e89 e91"/>
    </vehicle>
    <vehicle id="car3638" type="car_passenger" depart="84924.00">
        <route edges="e340 -e183 e184 -e180 e181 e159 e331 e335 e342"/>
    </vehicle>
    <vehicle id="car3639" type="car_passenger" depart="84942.00">
        <route edges="-e226 e225 e228 -e223 -e221"/>
    </vehicle>
    <vehicle id="car3640" type="car_passenger" depart="84960.00">
        <route edges="-e137 e136 e138 e140 e141"/>
    </vehicle>
    <vehicle id="car3641" type="car_passenger" depart="84978.00">
        <route edges="e8"/>
    </vehicle>
    <vehicle id="car3642" type="car_passenger" depart="84996.00">
        <route edges="e78 e122 -e23 e24"/>
    </vehicle>
    <vehicle id="car3643" type="car_passenger" depart="85014.00">
        <route edges="-e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car3644" type="car_passenger" depart="85032.00">
        <route edges="e356 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car3645" type="car_passenger" depart="85050.00">
        <route edges="e82 e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306"/>
    </vehicle>
    <vehicle id="car3646" type="car_passenger" depart="85068.00">
        <route edges="-e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car3647" type="car_passenger" depart="85086.00">
        <route edges="-e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285"/>
    </vehicle>
    <vehicle id="car3648" type="car_passenger" depart="85104.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e281"/>
    </vehicle>
    <vehicle id="car3649" type="car_passenger" depart="85122.00">
        <route edges="e331 e336 e168 e351 -e170 e171 e172 e174 -e61"/>
    </vehicle>
    <vehicle id="car3650" type="car_passenger" depart="85140.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229"/>
    </vehicle>
    <vehicle id="car3651" type="car_passenger" depart="85158.00">
        <route edges="e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149"/>
    </vehicle>
    <vehicle id="car3652" type="car_passenger" depart="85176.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262"/>
    </vehicle>
    <vehicle id="car3653" type="car_passenger" depart="85194.00">
        <route edges="e17 -e20 e19 e366 e26 e124 e27 e175 e30 e74 e76 e157"/>
    </vehicle>
    <vehicle id="car3654" type="car_passenger" depart="85212.00">
        <route edges="-e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77"/>
    </vehicle>
    <vehicle id="car3655" type="car_passenger" depart="85230.00">
        <route edges="e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3656" type="car_passenger" depart="85248.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3657" type="car_passenger" depart="85266.00">
        <route edges="e114 -e40 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 -e208 e209 -e205 e206"/>
    </vehicle>
    <vehicle id="car3658" type="car_passenger" depart="85284.00">
        <route edges="e0 e1 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70"/>
    </vehicle>
    <vehicle id="car3659" type="car_passenger" depart="85302.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car3660" type="car_passenger" depart="85320.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car3661" type="car_passenger" depart="85338.00">
        <route edges="-e40 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173"/>
    </vehicle>
    <vehicle id="car3662" type="car_passenger" depart="85356.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 -e304 e306 -e281 e282"/>
    </vehicle>
    <vehicle id="car3663" type="car_passenger" depart="85374.00">
        <route edges="e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42"/>
    </vehicle>
    <vehicle id="car3664" type="car_passenger" depart="85392.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131 e127"/>
    </vehicle>
    <vehicle id="car3665" type="car_passenger" depart="85410.00">
        <route edges="-e302 -e301 -e298 e300 -e304"/>
    </vehicle>
    <vehicle id="car3666" type="car_passenger" depart="85428.00">
        <route edges="e345 e202 -e200 e201 -e197 e198 e163 e164 e160 e162 -e211"/>
    </vehicle>
    <vehicle id="car3667" type="car_passenger" depart="85446.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e69 e71 e115 e321 e121 e36 e38"/>
    </vehicle>
    <vehicle id="car3668" type="car_passenger" depart="85464.00">
        <route edges="e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car3669" type="car_passenger" depart="85482.00">
        <route edges="e93 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334 e254 e316"/>
    </vehicle>
    <vehicle id="car3670" type="car_passenger" depart="85500.00">
        <route edges="e112 -e109 e110 -e38 e37 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343"/>
    </vehicle>
    <vehicle id="car3671" type="car_passenger" depart="85518.00">
        <route edges="e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149"/>
    </vehicle>
    <vehicle id="car3672" type="car_passenger" depart="85536.00">
        <route edges="e61 e185 -e172 e173 e170 e358 e352 e337 e332 e187 e357 -e150 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car3673" type="car_passenger" depart="85554.00">
        <route edges="e239 e234 e235 e237 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car3674" type="car_passenger" depart="85572.00">
        <route edges="e130 e133 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e4 e88 -e85"/>
    </vehicle>
    <vehicle id="car3675" type="car_passenger" depart="85590.00">
        <route edges="e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e299 e301 -e303"/>
    </vehicle>
    <vehicle id="car3676" type="car_passenger" depart="85608.00">
        <route edges="e45 e60 e63 e66 e70 e147 -e144 e145 -e141 e142 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car3677" type="car_passenger" depart="85626.00">
        <route edges="e351 -e170 e171 e172 e174 -e61 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e76"/>
    </vehicle>
    <vehicle id="car3678" type="car_passenger" depart="85644.00">
        <route edges="e71 e115 e321 e120 e125 e72 e74 e76 -e152 e151 e153 e155"/>
    </vehicle>
    <vehicle id="car3679" type="car_passenger" depart="85662.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e271"/>
    </vehicle>
    <vehicle id="car3680" type="car_passenger" depart="85680.00">
        <route edges="-e141 e142 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95"/>
    </vehicle>
    <vehicle id="car3681" type="car_passenger" depart="85698.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e356 e181"/>
    </vehicle>
    <vehicle id="car3682" type="car_passenger" depart="85716.00">
        <route edges="e100 e19 e366 e26 e124 e27 e175 e29 e31 e32 e35 e125 e72"/>
    </vehicle>
    <vehicle id="car3683" type="car_passenger" depart="85734.00">
        <route edges="e356 e181 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227"/>
    </vehicle>
    <vehicle id="car3684" type="car_passenger" depart="85752.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5 e7 e8"/>
    </vehicle>
    <vehicle id="car3685" type="car_passenger" depart="85770.00">
        <route edges="-e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336 e168 e351 -e170"/>
    </vehicle>
    <vehicle id="car3686" type="car_passenger" depart="85788.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e153"/>
    </vehicle>
    <vehicle id="car3687" type="car_passenger" depart="85806.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 e137"/>
    </vehicle>
    <vehicle id="car3688" type="car_passenger" depart="85824.00">
        <route edges="-e261 e262 -e245 e244 e246"/>
    </vehicle>
    <vehicle id="car3689" type="car_passenger" depart="85842.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e328"/>
    </vehicle>
    <vehicle id="car3690" type="car_passenger" depart="85860.00">
        <route edges="-e249 -e246 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223"/>
    </vehicle>
    <vehicle id="car3691" type="car_passenger" depart="85878.00">
        <route edges="e267 e269 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3692" type="car_passenger" depart="85896.00">
        <route edges="e289 e223 e224"/>
    </vehicle>
    <vehicle id="car3693" type="car_passenger" depart="85914.00">
        <route edges="e102 -e33"/>
    </vehicle>
    <vehicle id="car3694" type="car_passenger" depart="85932.00">
        <route edges="-e302 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car3695" type="car_passenger" depart="85950.00">
        <route edges="-e93 e94 e95 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car3696" type="car_passenger" depart="85968.00">
        <route edges="e330 e26 e124 e28 e100 e20 e80 e81 e343 e10 e12 e97 e101 e102"/>
    </vehicle>
    <vehicle id="car3697" type="car_passenger" depart="85986.00">
        <route edges="e113 -e40 e39 e119 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327 e89"/>
    </vehicle>
    <vehicle id="car3698" type="car_passenger" depart="86004.00">
        <route edges="-e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132 -e130 e131"/>
    </vehicle>
    <vehicle id="car3699" type="car_passenger" depart="86022.00">
        <route edges="e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e65 e42"/>
    </vehicle>
    <vehicle id="car3700" type="car_passenger" depart="86040.00">
        <route edges="e23 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137"/>
    </vehicle>
    <vehicle id="car3701" type="car_passenger" depart="86058.00">
        <route edges="e25 e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345"/>
    </vehicle>
    <vehicle id="car3702" type="car_passenger" depart="86076.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116"/>
    </vehicle>
    <vehicle id="car3703" type="car_passenger" depart="86094.00">
        <route edges="-e16 e15 e343 e10 e12 e97 e101 e102 e104"/>
    </vehicle>
    <vehicle id="car3704" type="car_passenger" depart="86112.00">
        <route edges="e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122"/>
    </vehicle>
    <vehicle id="car3705" type="car_passenger" depart="86130.00">
        <route edges="e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car3706" type="car_passenger" depart="86148.00">
        <route edges="e162 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e123 e124 e28"/>
    </vehicle>
    <vehicle id="car3707" type="car_passenger" depart="86166.00">
        <route edges="e248 -e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 -e223"/>
    </vehicle>
    <vehicle id="car3708" type="car_passenger" depart="86184.00">
        <route edges="-e232 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car3709" type="car_passenger" depart="86202.00">
        <route edges="e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12"/>
    </vehicle>
    <vehicle id="car3710" type="car_passenger" depart="86220.00">
        <route edges="e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51"/>
    </vehicle>
    <vehicle id="car3711" type="car_passenger" depart="86238.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321"/>
    </vehicle>
    <vehicle id="car3712" type="car_passenger" depart="86256.00">
        <route edges="e5 e7 e8 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car3713" type="car_passenger" depart="86274.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180 e182"/>
    </vehicle>
    <vehicle id="car3714" type="car_passenger" depart="86292.00">
        <route edges="-e287 -e285 -e231 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car3715" type="car_passenger" depart="86310.00">
        <route edges="e228 e224 e226 e250 e251 -e300 e299"/>
    </vehicle>
    <vehicle id="car3716" type="car_passenger" depart="86328.00">
        <route edges="-e284 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car3717" type="car_passenger" depart="86346.00">
        <route edges="-e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54"/>
    </vehicle>
    <vehicle id="car3718" type="car_passenger" depart="86364.00">
        <route edges="e139 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34"/>
    </vehicle>
    <vehicle id="car3719" type="car_passenger" depart="86382.00">
        <route edges="-e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205"/>
    </vehicle>
    <vehicle id="car3720" type="car_passenger" depart="86400.00">
        <route edges="e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car3721" type="car_passenger" depart="86418.00">
        <route edges="e100 e20 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car3722" type="car_passenger" depart="86436.00">
        <route edges="e221 e223 e224 e226 e250 e251"/>
    </vehicle>
    <vehicle id="car3723" type="car_passenger" depart="86454.00">
        <route edges="e103 e107 -e97 -e12 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 -e178 e179"/>
    </vehicle>
    <vehicle id="car3724" type="car_passenger" depart="86472.00">
        <route edges="-e302 -e301 -e298 e300 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3725" type="car_passenger" depart="86490.00">
        <route edges="-e70 e68 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 -e280 e279"/>
    </vehicle>
    <vehicle id="car3726" type="car_passenger" depart="86508.00">
        <route edges="e87 -e4 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44"/>
    </vehicle>
    <vehicle id="car3727" type="car_passenger" depart="86526.00">
        <route edges="e138 e140 e142 e150 e158 e355 e159 e331 e336 e168 e351 -e170 e171 e172 e174"/>
    </vehicle>
    <vehicle id="car3728" type="car_passenger" depart="86544.00">
        <route edges="e203 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225"/>
    </vehicle>
    <vehicle id="car3729" type="car_passenger" depart="86562.00">
        <route edges="e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97 e101"/>
    </vehicle>
    <vehicle id="car3730" type="car_passenger" depart="86580.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357"/>
    </vehicle>
    <vehicle id="car3731" type="car_passenger" depart="86598.00">
        <route edges="e296 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e5"/>
    </vehicle>
    <vehicle id="car3732" type="car_passenger" depart="86616.00">
        <route edges="e176 -e64 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104"/>
    </vehicle>
    <vehicle id="car3733" type="car_passenger" depart="86634.00">
        <route edges="e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276 -e275"/>
    </vehicle>
    <vehicle id="car3734" type="car_passenger" depart="86652.00">
        <route edges="e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324"/>
    </vehicle>
    <vehicle id="car3735" type="car_passenger" depart="86670.00">
        <route edges="e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car3736" type="car_passenger" depart="86688.00">
        <route edges="e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 -e203 e204 e205 e207 e208"/>
    </vehicle>
    <vehicle id="car3737" type="car_passenger" depart="86706.00">
        <route edges="e165 e197 e199 e200 e350 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288"/>
    </vehicle>
    <vehicle id="car3738" type="car_passenger" depart="86724.00">
        <route edges="e123 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car3739" type="car_passenger" depart="86742.00">
        <route edges="e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e336"/>
    </vehicle>
    <vehicle id="car3740" type="car_passenger" depart="86760.00">
        <route edges="e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car3741" type="car_passenger" depart="86778.00">
        <route edges="e325 e213 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e167 e178"/>
    </vehicle>
    <vehicle id="car3742" type="car_passenger" depart="86796.00">
        <route edges="e310 e260 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185"/>
    </vehicle>
    <vehicle id="car3743" type="car_passenger" depart="86814.00">
        <route edges="e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3744" type="car_passenger" depart="86832.00">
        <route edges="-e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3745" type="car_passenger" depart="86850.00">
        <route edges="-e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72"/>
    </vehicle>
    <vehicle id="car3746" type="car_passenger" depart="86868.00">
        <route edges="-e20 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 -e296"/>
    </vehicle>
    <vehicle id="car3747" type="car_passenger" depart="86886.00">
        <route edges="-e296 e297 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 -e136 -e135 e134 -e132"/>
    </vehicle>
    <vehicle id="car3748" type="car_passenger" depart="86904.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e254"/>
    </vehicle>
    <vehicle id="car3749" type="car_passenger" depart="86922.00">
        <route edges="-e232 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261"/>
    </vehicle>
    <vehicle id="car3750" type="car_passenger" depart="86940.00">
        <route edges="e126 e127 e129 e135 e137 -e154 -e151 e152 e157 e77 e79 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e119"/>
    </vehicle>
    <vehicle id="car3751" type="car_passenger" depart="86958.00">
        <route edges="e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221"/>
    </vehicle>
    <vehicle id="car3752" type="car_passenger" depart="86976.00">
        <route edges="e217 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car3753" type="car_passenger" depart="86994.00">
        <route edges="e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53"/>
    </vehicle>
    <vehicle id="car3754" type="car_passenger" depart="87012.00">
        <route edges="-e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138"/>
    </vehicle>
    <vehicle id="car3755" type="car_passenger" depart="87030.00">
        <route edges="e323 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 -e93"/>
    </vehicle>
    <vehicle id="car3756" type="car_passenger" depart="87048.00">
        <route edges="e106 -e104 -e102 -e101 -e97 -e12 e11 e13 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3757" type="car_passenger" depart="87066.00">
        <route edges="-e91 e92 e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e334"/>
    </vehicle>
    <vehicle id="car3758" type="car_passenger" depart="87084.00">
        <route edges="e253 e255 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270 e272 -e276"/>
    </vehicle>
    <vehicle id="car3759" type="car_passenger" depart="87102.00">
        <route edges="-e33 e32 e35 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3"/>
    </vehicle>
    <vehicle id="car3760" type="car_passenger" depart="87120.00">
        <route edges="e77 e79 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3761" type="car_passenger" depart="87138.00">
        <route edges="e178 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80"/>
    </vehicle>
    <vehicle id="car3762" type="car_passenger" depart="87156.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163"/>
    </vehicle>
    <vehicle id="car3763" type="car_passenger" depart="87174.00">
        <route edges="e303 -e301 -e298 e300 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3764" type="car_passenger" depart="87192.00">
        <route edges="e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 e231 e285 e287 e288 e290 e291 e293"/>
    </vehicle>
    <vehicle id="car3765" type="car_passenger" depart="87210.00">
        <route edges="e193 -e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3766" type="car_passenger" depart="87228.00">
        <route edges="e167 e179 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 -e300"/>
    </vehicle>
    <vehicle id="car3767" type="car_passenger" depart="87246.00">
        <route edges="e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191"/>
    </vehicle>
    <vehicle id="car3768" type="car_passenger" depart="87264.00">
        <route edges="e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195"/>
    </vehicle>
    <vehicle id="car3769" type="car_passenger" depart="87282.00">
        <route edges="e286 e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e68 e41"/>
    </vehicle>
    <vehicle id="car3770" type="car_passenger" depart="87300.00">
        <route edges="e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e11 e14"/>
    </vehicle>
    <vehicle id="car3771" type="car_passenger" depart="87318.00">
        <route edges="e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e346 -e203 e204"/>
    </vehicle>
    <vehicle id="car3772" type="car_passenger" depart="87336.00">
        <route edges="e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 -e238"/>
    </vehicle>
    <vehicle id="car3773" type="car_passenger" depart="87354.00">
        <route edges="-e12 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3774" type="car_passenger" depart="87372.00">
        <route edges="e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235"/>
    </vehicle>
    <vehicle id="car3775" type="car_passenger" depart="87390.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e259"/>
    </vehicle>
    <vehicle id="car3776" type="car_passenger" depart="87408.00">
        <route edges="e156 -e153 e154 -e137 e136 e138 e140 e141 e143 e144 e146 -e70 e68 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car3777" type="car_passenger" depart="87426.00">
        <route edges="e126 e127 e128 e130 e133 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 e338 e163 e165 e197 e199 e200 e350 e345"/>
    </vehicle>
    <vehicle id="car3778" type="car_passenger" depart="87444.00">
        <route edges="e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car3779" type="car_passenger" depart="87462.00">
        <route edges="e37 e321 e120 e125 e73 e31 e33 e104 e105"/>
    </vehicle>
    <vehicle id="car3780" type="car_passenger" depart="87480.00">
        <route edges="e316 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e116 e117 e40"/>
    </vehicle>
    <vehicle id="car3781" type="car_passenger" depart="87498.00">
        <route edges="e90 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335"/>
    </vehicle>
    <vehicle id="car3782" type="car_passenger" depart="87516.00">
        <route edges="e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3783" type="car_passenger" depart="87534.00">
        <route edges="e156 -e153 -e151 e152 e157 e77 e79 e175 e29"/>
    </vehicle>
    <vehicle id="car3784" type="car_passenger" depart="87552.00">
        <route edges="-e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e121 e36"/>
    </vehicle>
    <vehicle id="car3785" type="car_passenger" depart="87570.00">
        <route edges="e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223"/>
    </vehicle>
    <vehicle id="car3786" type="car_passenger" depart="87588.00">
        <route edges="e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e83 -e0"/>
    </vehicle>
    <vehicle id="car3787" type="car_passenger" depart="87606.00">
        <route edges="e115 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49"/>
    </vehicle>
    <vehicle id="car3788" type="car_passenger" depart="87624.00">
        <route edges="e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294"/>
    </vehicle>
    <vehicle id="car3789" type="car_passenger" depart="87642.00">
        <route edges="e280 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e356"/>
    </vehicle>
    <vehicle id="car3790" type="car_passenger" depart="87660.00">
        <route edges="-e247 -e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 e54 e56"/>
    </vehicle>
    <vehicle id="car3791" type="car_passenger" depart="87678.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e167 e178"/>
    </vehicle>
    <vehicle id="car3792" type="car_passenger" depart="87696.00">
        <route edges="e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268"/>
    </vehicle>
    <vehicle id="car3793" type="car_passenger" depart="87714.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e137"/>
    </vehicle>
    <vehicle id="car3794" type="car_passenger" depart="87732.00">
        <route edges="-e245 -e242 -e240 e241 e311 e312 -e233"/>
    </vehicle>
    <vehicle id="car3795" type="car_passenger" depart="87750.00">
        <route edges="-e101 -e97 -e12 e11 e14 e19 e365 e329"/>
    </vehicle>
    <vehicle id="car3796" type="car_passenger" depart="87768.00">
        <route edges="e84 e2 e3 e5 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e306 e304 -e300 e299 e301"/>
    </vehicle>
    <vehicle id="car3797" type="car_passenger" depart="87786.00">
        <route edges="-e203 e204 e205 e207 e208 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71"/>
    </vehicle>
    <vehicle id="car3798" type="car_passenger" depart="87804.00">
        <route edges="e214 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e79 e175 e29"/>
    </vehicle>
    <vehicle id="car3799" type="car_passenger" depart="87822.00">
        <route edges="e274 e275 e276 e348 -e270 e271 e278 -e264 e265 -e261 e262 -e245 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 -e300 e298"/>
    </vehicle>
    <vehicle id="car3800" type="car_passenger" depart="87840.00">
        <route edges="e211 e338 e163 e164 e161 e342 e166 e336 e169 e176 -e64 e63 e66 e68"/>
    </vehicle>
    <vehicle id="car3801" type="car_passenger" depart="87858.00">
        <route edges="e122 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258"/>
    </vehicle>
    <vehicle id="car3802" type="car_passenger" depart="87876.00">
        <route edges="-e191 e192 e325 e213 e345 e202 -e200 e201"/>
    </vehicle>
    <vehicle id="car3803" type="car_passenger" depart="87894.00">
        <route edges="e221 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75"/>
    </vehicle>
    <vehicle id="car3804" type="car_passenger" depart="87912.00">
        <route edges="e297 -e226 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e245 e258 e260 e261 e263 e264 e266 e267 e268 e270"/>
    </vehicle>
    <vehicle id="car3805" type="car_passenger" depart="87930.00">
        <route edges="e171 e172 e174 -e61 -e45 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244 e247"/>
    </vehicle>
    <vehicle id="car3806" type="car_passenger" depart="87948.00">
        <route edges="-e64 e62 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333"/>
    </vehicle>
    <vehicle id="car3807" type="car_passenger" depart="87966.00">
        <route edges="e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car3808" type="car_passenger" depart="87984.00">
        <route edges="e219 e334 e254"/>
    </vehicle>
    <vehicle id="car3809" type="car_passenger" depart="88002.00">
        <route edges="e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154"/>
    </vehicle>
    <vehicle id="car3810" type="car_passenger" depart="88020.00">
        <route edges="-e244 -e242 -e240 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e61 e185 -e172 e173 e170"/>
    </vehicle>
    <vehicle id="car3811" type="car_passenger" depart="88038.00">
        <route edges="e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car3812" type="car_passenger" depart="88056.00">
        <route edges="e121 e36 e37 e320 e117 e39 e118 e41 e42 e43 e45 e61 e185 -e172 e173 e170 e358 e352 e337 e332 e187 e356 e180"/>
    </vehicle>
    <vehicle id="car3813" type="car_passenger" depart="88074.00">
        <route edges="e238 e241 e311 e312 -e233 -e230 -e229 -e227 e228 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e343 e10 e12 -e95 e96"/>
    </vehicle>
    <vehicle id="car3814" type="car_passenger" depart="88092.00">
        <route edges="e199 e200 e350 e346 e354"/>
    </vehicle>
    <vehicle id="car3815" type="car_passenger" depart="88110.00">
        <route edges="e23 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e38 e108"/>
    </vehicle>
    <vehicle id="car3816" type="car_passenger" depart="88128.00">
        <route edges="e251 -e304 e306 -e308 e309 e221 e223 e224 e225 e227 e229 e231"/>
    </vehicle>
    <vehicle id="car3817" type="car_passenger" depart="88146.00">
        <route edges="-e104 -e33 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e285 e287 e288 e290 e291 e294 e295"/>
    </vehicle>
    <vehicle id="car3818" type="car_passenger" depart="88164.00">
        <route edges="e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314"/>
    </vehicle>
    <vehicle id="car3819" type="car_passenger" depart="88182.00">
        <route edges="e99 e330 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233"/>
    </vehicle>
    <vehicle id="car3820" type="car_passenger" depart="88200.00">
        <route edges="e287 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150 e149 -e138 e139 -e154 e153 e155"/>
    </vehicle>
    <vehicle id="car3821" type="car_passenger" depart="88218.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e230 e233 e314 e313 e235 e237 -e241 e240 e242 e244"/>
    </vehicle>
    <vehicle id="car3822" type="car_passenger" depart="88236.00">
        <route edges="-e67 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367"/>
    </vehicle>
    <vehicle id="car3823" type="car_passenger" depart="88254.00">
        <route edges="e226 e250 e251 e315 e253 e255 -e219 e220 e256 e363 e191 -e193 e194 e195 e324 e338 e163 e164 e161 e342"/>
    </vehicle>
    <vehicle id="car3824" type="car_passenger" depart="88272.00">
        <route edges="-e18 -e16 e15 e343 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46"/>
    </vehicle>
    <vehicle id="car3825" type="car_passenger" depart="88290.00">
        <route edges="e143 e144 e146 -e70 e68 e41 e42 e43 e45 e60 e63 e67"/>
    </vehicle>
    <vehicle id="car3826" type="car_passenger" depart="88308.00">
        <route edges="-e293 -e291 e292 -e288 e289 e223 e224 e226 e250 e251 e315 e253 e255 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 e344 e82 e84 e2 e3 e6 e327"/>
    </vehicle>
    <vehicle id="car3827" type="car_passenger" depart="88326.00">
        <route edges="e206 e203 e353 e345 e202 -e200 e201 -e197 e198 e163 e164 e161 e342 e166 e337 e332 e187 e357 -e150"/>
    </vehicle>
    <vehicle id="car3828" type="car_passenger" depart="88344.00">
        <route edges="e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e30 e74 e76 -e152 e151 e154 -e137 -e135 e134 -e132 -e130 e131 -e126"/>
    </vehicle>
    <vehicle id="car3829" type="car_passenger" depart="88362.00">
        <route edges="e193 -e191 e192 e326 e364 e217 e219 e333 -e308 e309 e221 e223 e224 e225 e227 e229 e231 e286"/>
    </vehicle>
    <vehicle id="car3830" type="car_passenger" depart="88380.00">
        <route edges="e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e306 e304 e315"/>
    </vehicle>
    <vehicle id="car3831" type="car_passenger" depart="88398.00">
        <route edges="e223 e224 e225 e227 e229 e230"/>
    </vehicle>
    <vehicle id="car3832" type="car_passenger" depart="88416.00">
        <route edges="e222 -e282 e283 -e333 -e219 e220 e256 -e190 -e188 e189 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 -e20"/>
    </vehicle>
    <vehicle id="car3833" type="car_passenger" depart="88434.00">
        <route edges="-e137 e136 e138 e140 e142 e150 e158 e355 e159 e331 e335 e341 e160 e162 -e324 -e195 e196 e193 -e191 e192 e326 e364 e217 e219 e333 -e283"/>
    </vehicle>
    <vehicle id="car3834" type="car_passenger" depart="88452.00">
        <route edges="e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e347 e214 e326 e364 e217 e219 e333 -e308"/>
    </vehicle>
    <vehicle id="car3835" type="car_passenger" depart="88470.00">
        <route edges="e20 e80 e81 -e15 e16 e18"/>
    </vehicle>
    <vehicle id="car3836" type="car_passenger" depart="88488.00">
        <route edges="e50 -e46 e47 -e58 e59 -e44 e45 e60 e64 e177 -e169"/>
    </vehicle>
    <vehicle id="car3837" type="car_passenger" depart="88506.00">
        <route edges="e186 e357 -e150 e149 -e138 e139 -e154 -e151 e152 e157 e77 e78 e122 e367 e80 e81 e343 e10 e12 e97"/>
    </vehicle>
    <vehicle id="car3838" type="car_passenger" depart="88524.00">
        <route edges="e93 e328 e7 e8 e10 e11 e14 e19 e366 e26 e124 e27 e175 e29 e31 e32 e34 e36 e37 e320 e117 e39 e118 e41 e42 e43 e44 e360 e58 e362 e46 e48 e49 e51 e52 e55 e210 e216 e353 e345 e202"/>
    </vehicle>
    <vehicle id="car3839" type="car_passenger" depart="88542.00">
        <route edges="-e191 e192 e325 e213 e346 e354 -e210 -e55 -e52 e53 -e49 e50 -e46 e47 -e58 e59 -e44 e45 e60 e63 e66 e69 e71 e115 e321 e120 e125 e72 e74 e75 e77 e78 e122 e367 e80 e81 -e15 e16"/>
    </vehicle>
</routes>
