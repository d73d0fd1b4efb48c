from setuptools import find_packages, setup

package_name = 'vessel_control'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    description='Control laws and controller nodes of the marine vessel emulator',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'thrust_allocator = vessel_control.nodes.thrust_allocator:main',
            'station_keeping = vessel_control.nodes.station_keeping:main',
            'depth_pitch = vessel_control.nodes.depth_pitch:main',
            'trim = vessel_control.nodes.trim:main',
            'heading = vessel_control.nodes.heading:main',
            'foil_height = vessel_control.nodes.foil_height:main',
        ],
        # each executable's Law, loaded without rclpy (vessel_sim/registry.py law_class)
        'vessel_sim.plugins': [
            'law.thrust_allocator = vessel_control.controllers.thrust_allocator:ThrustAllocator',
            'law.station_keeping = vessel_control.controllers.station_keeping:StationKeeping',
            'law.depth_pitch = vessel_control.controllers.depth_pitch:DepthPitch',
            'law.trim = vessel_control.controllers.trim:Trim',
            'law.heading = vessel_control.controllers.heading:Heading',
            'law.foil_height = vessel_control.controllers.foil_height:FoilHeight',
        ],
    },
)
